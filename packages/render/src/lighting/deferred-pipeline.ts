/**
 * The screen-space half of the deferred pipeline, after the geometry has filled the G-buffer:
 * SSAO → Gaussian blur x → blur y → depth-gradient silhouettes → composite into the canvas.
 * Passes a mode does not need are skipped (phong never gets here).
 */
import fullscreenVert from '../../../../shaders/fullscreen.vert?raw';
import ssaoFrag from '../../../../shaders/ssao.frag?raw';
import blurFrag from '../../../../shaders/blur.frag?raw';
import edgesFrag from '../../../../shaders/edges.frag?raw';
import compositeFrag from '../../../../shaders/composite.frag?raw';
import type { ViewState } from '../scene-renderer.ts';
import { ProgramCache, type Defines, type ProgramInfo } from '../shader-source.ts';
import { AO_MAX_SAMPLES, BLUR_MAX_RADIUS, usesAo, usesToon, type LightingSettings } from './lighting-settings.ts';
import type { PassTimer } from './pass-timer.ts';
import {
  createColorTarget, createGBuffer, createNoiseTexture, deleteColorTarget, deleteGBuffer,
  type ColorTarget, type GBuffer,
} from './render-targets.ts';
import { hemisphereKernel, rotationNoise } from './ssao-kernel.ts';

interface Targets {
  width: number;
  height: number;
  gbuffer: GBuffer;
  ao: ColorTarget;
  blurTmp: ColorTarget;
  edges: ColorTarget;
}

export class DeferredPipeline {
  private readonly programs: ProgramCache;
  private readonly vao: WebGLVertexArrayObject;
  private readonly noise: WebGLTexture;
  private readonly kernel = hemisphereKernel(AO_MAX_SAMPLES);
  private targets: Targets | null = null;

  /** The G-buffer's depth texture (valid after beginGeometry). */
  get depthTexture(): WebGLTexture | null {
    return this.targets?.gbuffer.depth ?? null;
  }

  constructor(private readonly gl: WebGL2RenderingContext) {
    this.programs = new ProgramCache(gl);
    this.vao = gl.createVertexArray()!;
    this.noise = createNoiseTexture(gl, rotationNoise());
  }

  /** Bind the G-buffer (created or resized as needed) and clear it: albedo 0, normal/depth 0 (= background). */
  beginGeometry(width: number, height: number): void {
    const gl = this.gl;
    const t = this.ensureTargets(width, height);
    gl.bindFramebuffer(gl.FRAMEBUFFER, t.gbuffer.framebuffer);
    gl.viewport(0, 0, width, height);
    gl.depthMask(true);
    gl.clearBufferfv(gl.COLOR, 0, [0, 0, 0, 0]);
    gl.clearBufferfv(gl.COLOR, 1, [0, 0, 0, 0]);
    gl.clearBufferfv(gl.DEPTH, 0, [1]);
  }

  /** Run the screen-space passes for `s` and composite into the default framebuffer. */
  resolve(view: ViewState, s: LightingSettings, background: readonly number[], timer: PassTimer): void {
    const gl = this.gl;
    const t = this.targets!;
    gl.disable(gl.DEPTH_TEST);
    gl.depthMask(false);
    gl.disable(gl.BLEND);
    gl.disable(gl.CULL_FACE);
    gl.bindVertexArray(this.vao);
    const ao = usesAo(s.mode);
    const toon = usesToon(s.mode);
    const persp = view.perspective;

    if (ao) {
      timer.begin('ssao');
      const variant = s.aoProgram === 'variant';
      const p = this.pass(ssaoFrag, 'ssao.frag', { PERSPECTIVE: persp, AO_MAX_SAMPLES, AO_FIXED_SAMPLES: variant ? s.aoSamples : false }, t.ao);
      this.bindTextures(p, [['uNormalDepth', t.gbuffer.normalDepth], ['uNoise', this.noise]]);
      gl.uniformMatrix4fv(p.u('uProjection'), false, view.projection);
      gl.uniform3fv(p.u('uKernel'), this.kernel);
      gl.uniform1i(p.u('uSamples'), s.aoSamples);
      gl.uniform1f(p.u('uRadius'), s.aoRadius);
      gl.uniform2f(p.u('uNoiseScale'), t.width / 4, t.height / 4);
      gl.drawArrays(gl.TRIANGLES, 0, 3);
      if (s.blur > 0) {
        for (const [name, src, dst, step] of [
          ['blurX', t.ao, t.blurTmp, [1 / t.width, 0]],
          ['blurY', t.blurTmp, t.ao, [0, 1 / t.height]],
        ] as const) {
          timer.begin(name);
          const b = this.pass(blurFrag, 'blur.frag', { BLUR_MAX_RADIUS, BLUR_FIXED_RADIUS: variant ? s.blur : false }, dst);
          this.bindTextures(b, [['uSource', src.texture], ['uNormalDepth', t.gbuffer.normalDepth]]);
          gl.uniform2f(b.u('uStep'), step[0], step[1]);
          gl.uniform1i(b.u('uRadius'), s.blur);
          gl.uniform1f(b.u('uSigma'), Math.max(0.5, s.blur / 2));
          gl.drawArrays(gl.TRIANGLES, 0, 3);
        }
      }
    }
    if (toon) {
      timer.begin('edges');
      const p = this.pass(edgesFrag, 'edges.frag', {}, t.edges);
      this.bindTextures(p, [['uNormalDepth', t.gbuffer.normalDepth]]);
      gl.uniform2f(p.u('uTexel'), 1 / t.width, 1 / t.height);
      gl.uniform1f(p.u('uOutlineWidth'), s.outlineWidth);
      gl.uniform1f(p.u('uThreshold'), s.outlineThreshold);
      gl.drawArrays(gl.TRIANGLES, 0, 3);
    }

    timer.begin('composite');
    const c = this.pass(compositeFrag, 'composite.frag', { PERSPECTIVE: persp, USE_AO: ao, TOON: toon, OUTLINES: toon }, null);
    this.bindTextures(c, [['uAlbedo', t.gbuffer.albedo], ['uNormalDepth', t.gbuffer.normalDepth], ['uAo', t.ao.texture], ['uEdges', t.edges.texture]]);
    gl.uniformMatrix4fv(c.u('uProjection'), false, view.projection);
    gl.uniform3fv(c.u('uLightDir'), view.lightDirView);
    gl.uniform4f(c.u('uBackground'), background[0]!, background[1]!, background[2]!, background[3]!);
    gl.uniform1f(c.u('uColors'), !toon || s.colors ? 1 : 0);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
    timer.end();

    gl.bindVertexArray(null);
    for (let i = 0; i < 4; i++) {
      gl.activeTexture(gl.TEXTURE0 + i);
      gl.bindTexture(gl.TEXTURE_2D, null);
    }
    gl.activeTexture(gl.TEXTURE0);
    gl.depthMask(true);
    gl.enable(gl.DEPTH_TEST);
  }

  private pass(frag: string, name: string, defines: Defines, target: ColorTarget | null): ProgramInfo {
    const gl = this.gl;
    const p = this.programs.get('fullscreen.vert', fullscreenVert, name, frag, defines);
    gl.bindFramebuffer(gl.FRAMEBUFFER, target ? target.framebuffer : null);
    gl.viewport(0, 0, this.targets!.width, this.targets!.height);
    gl.useProgram(p.program);
    return p;
  }

  private bindTextures(p: ProgramInfo, list: [string, WebGLTexture][]): void {
    const gl = this.gl;
    list.forEach(([name, tex], i) => {
      gl.activeTexture(gl.TEXTURE0 + i);
      gl.bindTexture(gl.TEXTURE_2D, tex);
      gl.uniform1i(p.u(name), i);
    });
  }

  private ensureTargets(width: number, height: number): Targets {
    const t = this.targets;
    if (t && t.width === width && t.height === height) return t;
    if (t) this.deleteTargets(t);
    const gl = this.gl;
    this.targets = {
      width,
      height,
      gbuffer: createGBuffer(gl, width, height),
      ao: createColorTarget(gl, width, height),
      blurTmp: createColorTarget(gl, width, height),
      edges: createColorTarget(gl, width, height),
    };
    return this.targets;
  }

  private deleteTargets(t: Targets): void {
    deleteGBuffer(this.gl, t.gbuffer);
    for (const c of [t.ao, t.blurTmp, t.edges]) deleteColorTarget(this.gl, c);
  }

  dispose(): void {
    if (this.targets) this.deleteTargets(this.targets);
    this.targets = null;
    this.programs.dispose();
    this.gl.deleteVertexArray(this.vao);
    this.gl.deleteTexture(this.noise);
  }
}
