/**
 * Main-thread side of the brick-fetch worker: numbers the open requests and hands the current
 * request's replies to the listener (replies of an older request are dropped).
 */
import type { ResidencyScheme } from '@vizstream/render/volume-core';
import type { ImportanceMeasure } from './volume-meta.ts';
import type { VolumeBrickReply, VolumeMetaReply, VolumePreviewReply, VolumeWorkerReply, VolumeWorkerRequest } from './volume-protocol.ts';

export interface VolumeListener {
  meta(r: VolumeMetaReply): void;
  preview(r: VolumePreviewReply): void;
  brick(r: VolumeBrickReply): void;
  done(ms: number): void;
  error(message: string): void;
}

export interface VolumeFetchOptions {
  base: string;
  scheme: ResidencyScheme;
  measure: ImportanceMeasure;
  maxInFlight?: number;
  holdAfter?: number | null;
  /** Voxel precision of the plans (default 8). */
  bits?: 8 | 16;
}

export class VolumeClient {
  private readonly worker: Worker;
  private seq = 0;

  constructor(private readonly listener: VolumeListener) {
    this.worker = new Worker(new URL('./volume-worker.ts', import.meta.url), { type: 'module', name: 'vizstream-volume' });
    this.worker.onmessage = (ev: MessageEvent<VolumeWorkerReply>) => this.onReply(ev.data);
    this.worker.onerror = (ev: ErrorEvent) => {
      ev.preventDefault();
      this.listener.error(`Volume worker failed: ${ev.message || 'script error'}`);
    };
  }

  private send(m: VolumeWorkerRequest): void {
    this.worker.postMessage(m);
  }

  /** Starts fetching a variant; returns the request number. */
  open(o: VolumeFetchOptions): number {
    const seq = ++this.seq;
    this.send({ type: 'open', seq, base: o.base, scheme: o.scheme, measure: o.measure, maxInFlight: o.maxInFlight ?? 6, holdAfter: o.holdAfter ?? null, bits: o.bits ?? 8 });
    return seq;
  }

  get current(): number {
    return this.seq;
  }

  measure(measure: ImportanceMeasure): void {
    this.send({ type: 'measure', seq: this.seq, measure });
  }

  hold(holdAfter: number | null): void {
    this.send({ type: 'hold', seq: this.seq, holdAfter });
  }

  close(): void {
    this.seq++;
    this.send({ type: 'close' });
  }

  private onReply(r: VolumeWorkerReply): void {
    if (r.seq !== this.seq) return;
    switch (r.type) {
      case 'meta':
        return this.listener.meta(r);
      case 'preview':
        return this.listener.preview(r);
      case 'brick':
        return this.listener.brick(r);
      case 'done':
        return this.listener.done(r.ms);
      case 'error':
        return this.listener.error(r.message);
    }
  }
}
