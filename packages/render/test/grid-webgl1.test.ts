/**
 * Node-side checks of the WebGL 1.0 grid renderer: scene validation, loop bounds, texture uploads
 * and the shader sources, against a recording stand-in for the WebGL context. Pixels are checked
 * in a real browser by packages/render/dev/screenshot-grid-webgl1.mjs (coverage vs castRay).
 */
import { describe, expect, it } from 'vitest';
import { buildGrid } from '@vizstream/grid';
import { GridWebGL1Renderer, gridLoopBounds } from '../src/grid-webgl1/index.ts';
import type { SceneData } from '../src/scene-renderer.ts';
import fragSource from '../../../shaders/grid-webgl1.frag?raw';
import vertSource from '../../../shaders/grid-webgl1.vert?raw';

interface Call { name: string; args: unknown[] }

/** A WebGL1 context stand-in: every method records its call; a few return what a GPU would. */
function fakeCanvas(opts: { floatTextures?: boolean; fragDepth?: boolean; maxTextureSize?: number } = {}) {
  const calls: Call[] = [];
  const shaderSources: string[] = [];
  const gl = new Proxy({} as Record<string, unknown>, {
    get(_t, prop: string) {
      if (prop === 'MAX_TEXTURE_SIZE') return 0x0d33;
      if (prop === 'FLOAT') return 0x1406;
      if (prop === 'UNSIGNED_BYTE') return 0x1401;
      if (prop === 'ACTIVE_UNIFORMS') return 0x8b86;
      if (/^[A-Z0-9_]+$/.test(prop)) return prop; // other enums: their own names
      return (...args: unknown[]) => {
        calls.push({ name: prop, args });
        switch (prop) {
          case 'getExtension':
            if (args[0] === 'OES_texture_float') return opts.floatTextures === false ? null : {};
            if (args[0] === 'EXT_frag_depth') return opts.fragDepth === false ? null : {};
            return null;
          case 'getShaderPrecisionFormat': return { precision: 23, rangeMin: 127, rangeMax: 127 };
          case 'getParameter': return args[0] === 0x0d33 ? (opts.maxTextureSize ?? 4096) : 0;
          case 'getProgramParameter': return args[1] === 0x8b86 ? 0 : true;
          case 'getShaderParameter': return true;
          case 'shaderSource': shaderSources.push(args[1] as string); return undefined;
          case 'getAttribLocation': return 0;
          case 'isContextLost': return false;
          default: return prop.startsWith('create') ? { id: calls.length } : undefined;
        }
      };
    },
  });
  const canvas = { width: 0, height: 0, getContext: (kind: string) => (kind === 'webgl' ? gl : null) } as unknown as HTMLCanvasElement;
  return { canvas, calls, shaderSources };
}

function makeScene(n = 50): SceneData {
  const x = new Float32Array(n), y = new Float32Array(n), z = new Float32Array(n), radii = new Float32Array(n).fill(1.2);
  const positions = new Uint16Array(3 * n);
  for (let i = 0; i < n; i++) {
    positions.set([(i * 7919) % 65536, (i * 104729) % 65536, (i * 1299709) % 65536], 3 * i);
    x[i] = -5 + (positions[3 * i]! / 65535) * 10;
    y[i] = (positions[3 * i + 1]! / 65535) * 8;
    z[i] = 2 + (positions[3 * i + 2]! / 65535) * 6;
  }
  const grid = buildGrid(x, y, z, radii, { density: 5 });
  return {
    atomCount: n, bboxMin: [-5, 0, 2], bboxMax: [5, 8, 8], positions, radii,
    colors: new Uint8Array(4 * n).fill(200),
    groups: [{ start: 0, count: n, operators: new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0]) }],
    grid,
  };
}

describe('GridWebGL1Renderer (recording context)', () => {
  it('needs OES_texture_float, with a clear message', () => {
    const { canvas } = fakeCanvas({ floatTextures: false });
    expect(() => new GridWebGL1Renderer({ canvas })).toThrow(/OES_texture_float extension is missing/);
  });

  it('throws clearly without a grid or with unexpanded instance groups', () => {
    const { canvas } = fakeCanvas();
    const r = new GridWebGL1Renderer({ canvas });
    const scene = makeScene();
    expect(() => r.setScene({ ...scene, grid: undefined })).toThrow(/has no grid/);
    const twoOps = { ...scene, groups: [{ start: 0, count: 50, operators: new Float32Array(24) }] };
    expect(() => r.setScene(twoOps)).toThrow(/one group of all atoms with the identity operator/);
    const shifted = { ...scene, groups: [{ start: 0, count: 50, operators: new Float32Array([1, 0, 0, 5, 0, 1, 0, 0, 0, 0, 1, 0]) }] };
    expect(() => r.setScene(shifted)).toThrow(/identity operator/);
    const badGrid = { ...scene, grid: { ...scene.grid!, dims: [1, 1, 1] as [number, number, number] } };
    expect(() => r.setScene(badGrid)).toThrow(/dims 1×1×1 need 1/);
    expect(() => r.setColors(new Uint8Array(200))).toThrow(/setColors before setScene/);
  });

  it('uploads the four textures with the packed layouts and compiles with the loop bounds', () => {
    const { canvas, calls, shaderSources } = fakeCanvas({ fragDepth: false });
    const r = new GridWebGL1Renderer({ canvas });
    const scene = makeScene();
    r.setScene(scene);
    const uploads = calls.filter((c) => c.name === 'texImage2D');
    expect(uploads).toHaveLength(4);
    const [cells, list, atoms, colors] = uploads.map((c) => ({ w: c.args[3] as number, h: c.args[4] as number, type: c.args[7], data: c.args[8] as ArrayBufferView & { length: number } }));
    const nCells = scene.grid!.cells.length / 2;
    expect(cells!.w * cells!.h).toBeGreaterThanOrEqual(nCells / 2);
    expect(cells!.type).toBe(0x1406);
    expect(list!.w * list!.h).toBeGreaterThanOrEqual(scene.grid!.atomIndices.length / 4);
    expect(atoms!.w * atoms!.h).toBeGreaterThanOrEqual(50);
    const atomData = atoms!.data as Float32Array;
    expect(atomData[0]).toBeCloseTo(-5 + (scene.positions[0]! / 65535) * 10, 4);
    expect(atomData[3]).toBeCloseTo(1.2, 6);
    expect(colors!.type).toBe(0x1401);
    expect(colors!.data.length).toBe(colors!.w * colors!.h * 4);

    const bounds = gridLoopBounds(scene.grid!);
    const frag = shaderSources.find((s) => s.includes('gl_FragColor'))!;
    expect(frag).toContain(`#define MAX_STEPS ${bounds.maxSteps}`);
    expect(frag).toContain(`#define MAX_PER_CELL ${bounds.maxPerCell}`);
    expect(frag).not.toMatch(/^#define FRAG_DEPTH/m);
    expect(frag).toContain('vec3 blinnPhong('); // lighting chunk included
    expect(frag).toContain('float raySphere(');
    expect(frag).not.toContain('#include');

    // setColors reuses the texture with texSubImage2D, padded to the layout.
    r.setColors(new Uint8Array(200).fill(9));
    const sub = calls.filter((c) => c.name === 'texSubImage2D');
    expect(sub).toHaveLength(1);
    expect((sub[0]!.args[8] as Uint8Array).length).toBe(colors!.w * colors!.h * 4);
  });

  it('refuses a scene larger than the texture limit', () => {
    const { canvas } = fakeCanvas({ maxTextureSize: 4 });
    const r = new GridWebGL1Renderer({ canvas });
    expect(() => r.setScene(makeScene(200))).toThrow(/grid-webgl1 renderer: .*do not fit a 4×4 texture/);
  });

  it('draws the box once with a program per projection kind', () => {
    const { canvas, calls } = fakeCanvas();
    const r = new GridWebGL1Renderer({ canvas });
    r.resize(64, 64);
    r.setScene(makeScene());
    const view = new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -4, -60, 1]);
    const inv = new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 4, 60, 1]);
    const res = r.draw({ view, viewInverse: inv, projection: new Float32Array(16), eye: [0, 4, 60], width: 64, height: 64, lightDirView: [0, 0, 1], perspective: true, near: 1, far: 200 });
    expect(res.atomsDrawn).toBe(50);
    const draws = calls.filter((c) => c.name === 'drawElements');
    expect(draws).toHaveLength(1);
    expect(draws[0]!.args[1]).toBe(36);
    // Eye outside the box: the back faces are culled (front faces drawn).
    expect(calls.filter((c) => c.name === 'cullFace').at(-1)!.args[0]).toBe('BACK');
    // Eye inside the box: front faces culled, back faces drawn.
    r.draw({ view, viewInverse: inv, projection: new Float32Array(16), eye: [0, 4, 5], width: 64, height: 64, lightDirView: [0, 0, 1], perspective: true, near: 1, far: 200 });
    expect(calls.filter((c) => c.name === 'cullFace').at(-1)!.args[0]).toBe('FRONT');
  });
});

describe('grid-webgl1 shaders', () => {
  it('are GLSL ES 1.00 with constant loop bounds and EXT_frag_depth behind a define', () => {
    expect(vertSource).not.toContain('#version');
    expect(fragSource).not.toContain('#version');
    expect(fragSource).toMatch(/#ifdef FRAG_DEPTH\s*\n#extension GL_EXT_frag_depth : enable\s*\n#endif/);
    const loops = [...fragSource.matchAll(/for \(int \w+ = 0; \w+ < (\w+); \w+\+\+\)/g)].map((m) => m[1]);
    expect(loops).toEqual(['MAX_STEPS', 'MAX_PER_CELL']);
    const code = fragSource.replace(/\/\/[^\n]*/g, ''); // without comments
    expect(code).not.toMatch(/texelFetch|texture\(|\bin vec|\bout vec|\bflat\b/);
    expect(code).toContain('texture2D(');
  });

  it('loop bounds come from the grid', () => {
    const x = new Float32Array([0, 1, 2]), r = new Float32Array([1, 1, 1]);
    const g = buildGrid(x, x, x, r, { density: 20 });
    const b = gridLoopBounds(g);
    expect(b.maxSteps).toBe(g.dims[0] + g.dims[1] + g.dims[2]);
    expect(b.maxPerCell).toBe(g.stats.maxPerCell);
    expect(() => gridLoopBounds({ ...g, cells: new Uint32Array([0, 1_000_000, ...g.cells.subarray(2)]) })).toThrow(/beyond the/);
  });
});
