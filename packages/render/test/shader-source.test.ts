import { describe, expect, it } from 'vitest';
import { buildShaderSource, resolveIncludes, ShaderError } from '../src/shader-source.ts';

describe('shader sources', () => {
  const chunks = { 'a.glsl': 'float a() { return 1.0; }\n#include "b.glsl"\n', 'b.glsl': 'float b() { return 2.0; }\n' };

  it('resolves nested includes once each', () => {
    const out = resolveIncludes('#include "a.glsl"\n#include "b.glsl"\nvoid main() {}\n', 'x.frag', chunks);
    expect(out.match(/float b\(\)/g)?.length).toBe(1);
    expect(out).toContain('float a()');
    expect(out).not.toMatch(/^#include/m);
  });

  it('names the shader and the chunk when an include is missing', () => {
    expect(() => resolveIncludes('#include "nope.glsl"\n', 'x.frag', chunks)).toThrow(ShaderError);
    expect(() => resolveIncludes('#include "nope.glsl"\n', 'x.frag', chunks)).toThrow(/x\.frag.*nope\.glsl/);
  });

  it('puts defines right after #version', () => {
    const out = buildShaderSource('y.vert', '#version 300 es\nvoid main() {}\n', { PERSPECTIVE: true, N: 3, OFF: false }, chunks);
    expect(out.split('\n').slice(0, 3)).toEqual(['#version 300 es', '#define N 3', '#define PERSPECTIVE']);
    expect(out).not.toContain('OFF');
    expect(buildShaderSource('z.frag', 'void main() {}\n', { A: 1 }, chunks).startsWith('#define A 1\n')).toBe(true);
  });

  it('finds the real chunks in /shaders', () => {
    const out = buildShaderSource('t.frag', '#version 300 es\n#include "lighting.glsl"\n#include "ray-sphere.glsl"\n');
    expect(out).toContain('vec3 blinnPhong(');
    expect(out).toContain('float raySphere(');
  });
});
