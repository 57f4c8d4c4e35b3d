/** The first image's resolution divisor (preview-scale.ts): at least 4 pixels per preview voxel, at most a quarter per axis. */
import { describe, expect, it } from 'vitest';
import { previewScale } from '../src/volume/core.ts';

describe('previewScale', () => {
  it('a 64³ preview on a 1024×768 canvas is marched at a quarter of the resolution per axis', () => {
    expect(previewScale(1024, 768, [64, 64, 64])).toBe(4);
  });

  it('keeps at least 4 canvas pixels per preview voxel along the longer canvas side', () => {
    expect(previewScale(640, 480, [64, 64, 64])).toBe(2);
    expect(previewScale(768, 1024, [64, 64, 32])).toBe(4);
    expect(previewScale(1024, 768, [128, 128, 128])).toBe(2);
    expect(previewScale(512, 512, [128, 128, 128])).toBe(1);
  });

  it('small canvases and large previews stay at full resolution; never below a quarter', () => {
    expect(previewScale(64, 48, [64, 64, 64])).toBe(1);
    expect(previewScale(320, 240, [256, 256, 256])).toBe(1);
    expect(previewScale(8192, 8192, [16, 16, 16])).toBe(4);
  });
});
