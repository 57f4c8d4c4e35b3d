/**
 * A volume with its pyramid, and per brick size the layout and the importance measures — built
 * once and shared by every variant of that brick size. The server caches these; the CLI builds one.
 * Both produce their documents and bricks with the same @vizstream/volume functions (pack.ts), so
 * `bricks pack` writes exactly what the HTTP API serves.
 */
import {
  brickLayout,
  buildPyramid,
  checkEncodable,
  encodingInfo,
  importanceDoc,
  importanceJson,
  measureBricks,
  metaJson,
  volumeMeta,
  variantName,
  type BrickImportance,
  type BrickLayout,
  type EncodingInfo,
  type Pyramid,
  type Variant,
} from '@vizstream/volume';
import type { LoadedVolume } from './load-volume.ts';

interface PerSize {
  layout: BrickLayout;
  measures?: BrickImportance[];
  importance?: string;
  importanceMs?: number;
}

export class BuiltVolume {
  readonly pyramid: Pyramid;
  readonly version: string;
  readonly readMs: number;
  private readonly sizes = new Map<number, PerSize>();
  private readonly metas = new Map<string, string>();
  private readonly infos = new Map<string, EncodingInfo>();

  constructor(loaded: LoadedVolume) {
    this.pyramid = buildPyramid(loaded.volume, () => performance.now());
    this.version = loaded.version;
    this.readMs = loaded.readMs;
  }

  get buildMs(): number {
    return this.pyramid.buildMs;
  }

  /** Bytes held (all levels). */
  get bytes(): number {
    let n = 0;
    for (const l of this.pyramid.levels) n += l.data.byteLength;
    return n;
  }

  private perSize(brickSize: number): PerSize {
    let p = this.sizes.get(brickSize);
    if (p === undefined) {
      p = { layout: brickLayout(this.pyramid, brickSize) };
      this.sizes.set(brickSize, p);
    }
    return p;
  }

  layout(brickSize: number): BrickLayout {
    return this.perSize(brickSize).layout;
  }

  /** Throws VolumeError when the variant's brick format cannot address this layout. */
  check(v: Variant): void {
    checkEncodable(this.pyramid, this.layout(v.brickSize), v);
  }

  measures(brickSize: number): BrickImportance[] {
    const p = this.perSize(brickSize);
    if (p.measures === undefined) {
      const t0 = performance.now();
      p.measures = measureBricks(this.pyramid, p.layout);
      p.importanceMs = performance.now() - t0;
    }
    return p.measures;
  }

  importanceMs(brickSize: number): number | undefined {
    return this.sizes.get(brickSize)?.importanceMs;
  }

  importanceJson(brickSize: number): string {
    const p = this.perSize(brickSize);
    p.importance ??= importanceJson(importanceDoc(p.layout, this.measures(brickSize), this.version));
    return p.importance;
  }

  metaJson(v: Variant): string {
    const key = variantName(v);
    let m = this.metas.get(key);
    if (m === undefined) {
      m = metaJson(volumeMeta(this.pyramid, this.layout(v.brickSize), v, this.version));
      this.metas.set(key, m);
    }
    return m;
  }

  encoding(v: Variant): EncodingInfo {
    const key = variantName(v);
    let e = this.infos.get(key);
    if (e === undefined) {
      e = encodingInfo(this.pyramid, v);
      this.infos.set(key, e);
    }
    return e;
  }
}
