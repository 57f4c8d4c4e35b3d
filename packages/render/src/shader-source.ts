/**
 * Shader sources: real files in /shaders imported with Vite `?raw`, a tiny `#include "x.glsl"`
 * resolver, a define cache (the `#define` block goes right after `#version`) and program
 * compilation that throws with the shader name and the GL info log.
 */

/** Every `.glsl` chunk in /shaders, by file name (e.g. "lighting.glsl"). */
const CHUNKS: Record<string, string> = Object.fromEntries(
  Object.entries(import.meta.glob<string>('../../../shaders/*.glsl', { query: '?raw', import: 'default', eager: true })).map(
    ([path, text]) => [path.slice(path.lastIndexOf('/') + 1), text],
  ),
);

export type Defines = Record<string, string | number | boolean>;

export class ShaderError extends Error {
  constructor(
    readonly shaderName: string,
    readonly infoLog: string,
  ) {
    super(`shader "${shaderName}": ${infoLog.trim() || 'unknown error'}`);
    this.name = 'ShaderError';
  }
}

const INCLUDE_RE = /^[ \t]*#include[ \t]+"([^"]+)"[ \t]*$/gm;

/** Replace every `#include "name.glsl"` line with the chunk's text (recursively, once per chunk). */
export function resolveIncludes(source: string, shaderName: string, chunks: Record<string, string> = CHUNKS, seen = new Set<string>()): string {
  return source.replace(INCLUDE_RE, (_line, name: string) => {
    const chunk = chunks[name];
    if (chunk === undefined) throw new ShaderError(shaderName, `#include "${name}": no such chunk in shaders/ (have: ${Object.keys(chunks).join(', ')})`);
    if (seen.has(name)) return `// ${name} already included\n`;
    seen.add(name);
    return resolveIncludes(chunk, shaderName, chunks, seen);
  });
}

function defineBlock(defines: Defines): string {
  return Object.keys(defines)
    .sort()
    .map((k) => {
      const v = defines[k];
      if (v === false) return '';
      return v === true ? `#define ${k}\n` : `#define ${k} ${v}\n`;
    })
    .join('');
}

/** Insert `block` after the `#version` line (GLSL requires it first), or at the top if there is none. */
function insertAfterVersion(source: string, block: string): string {
  const m = /^[ \t]*#version[^\n]*\n/m.exec(source);
  if (!m) return block + source;
  const end = m.index + m[0].length;
  return source.slice(0, end) + block + source.slice(end);
}

const sourceCache = new Map<string, string>();

/** Preprocess a shader: defines after `#version`, includes resolved. Cached per (name, source, defines). */
export function buildShaderSource(name: string, source: string, defines: Defines = {}, chunks: Record<string, string> = CHUNKS): string {
  const block = defineBlock(defines);
  const key = `${name}\u0000${block}\u0000${source}`;
  let out = chunks === CHUNKS ? sourceCache.get(key) : undefined;
  if (out === undefined) {
    out = insertAfterVersion(resolveIncludes(source, name, chunks), block);
    if (chunks === CHUNKS) sourceCache.set(key, out);
  }
  return out;
}

type GL = WebGLRenderingContext | WebGL2RenderingContext;

function compileShader(gl: GL, type: number, name: string, source: string): WebGLShader {
  const shader = gl.createShader(type);
  if (!shader) throw new ShaderError(name, 'gl.createShader returned null (context lost?)');
  gl.shaderSource(shader, source);
  gl.compileShader(shader);
  if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS) && !gl.isContextLost()) {
    const log = gl.getShaderInfoLog(shader) ?? '';
    gl.deleteShader(shader);
    throw new ShaderError(name, `compile failed:\n${log}`);
  }
  return shader;
}

/** Compile and link; `name` is used in errors (e.g. "impostor.vert+impostor.frag"). */
export function compileProgram(gl: GL, name: string, vertexSource: string, fragmentSource: string): WebGLProgram {
  const [vName, fName] = name.includes('+') ? name.split('+') : [`${name}.vert`, `${name}.frag`];
  const vs = compileShader(gl, gl.VERTEX_SHADER, vName!, vertexSource);
  const fs = compileShader(gl, gl.FRAGMENT_SHADER, fName!, fragmentSource);
  const program = gl.createProgram();
  if (!program) throw new ShaderError(name, 'gl.createProgram returned null (context lost?)');
  gl.attachShader(program, vs);
  gl.attachShader(program, fs);
  gl.linkProgram(program);
  gl.deleteShader(vs);
  gl.deleteShader(fs);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS) && !gl.isContextLost()) {
    const log = gl.getProgramInfoLog(program) ?? '';
    gl.deleteProgram(program);
    throw new ShaderError(name, `link failed:\n${log}`);
  }
  return program;
}

export interface ProgramInfo {
  program: WebGLProgram;
  uniforms: Map<string, WebGLUniformLocation>;
  /** Location of a uniform (null if the compiler removed it). */
  u(name: string): WebGLUniformLocation | null;
}

/** Programs of one context, keyed by shader names and defines (the define cache). */
export class ProgramCache {
  private readonly programs = new Map<string, ProgramInfo>();

  constructor(private readonly gl: GL) {}

  get(vertName: string, vertSource: string, fragName: string, fragSource: string, defines: Defines = {}): ProgramInfo {
    const key = `${vertName}+${fragName}|${defineBlock(defines)}`;
    let info = this.programs.get(key);
    if (info) return info;
    const gl = this.gl;
    const program = compileProgram(gl, `${vertName}+${fragName}`, buildShaderSource(vertName, vertSource, defines), buildShaderSource(fragName, fragSource, defines));
    const uniforms = new Map<string, WebGLUniformLocation>();
    const n = gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS) as number;
    for (let i = 0; i < n; i++) {
      const active = gl.getActiveUniform(program, i);
      if (!active) continue;
      const uname = active.name.replace(/\[0\]$/, '');
      const loc = gl.getUniformLocation(program, active.name);
      if (loc) uniforms.set(uname, loc);
    }
    info = { program, uniforms, u: (name) => uniforms.get(name) ?? null };
    this.programs.set(key, info);
    return info;
  }

  dispose(): void {
    for (const p of this.programs.values()) this.gl.deleteProgram(p.program);
    this.programs.clear();
  }
}
