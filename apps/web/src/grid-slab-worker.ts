/// <reference lib="webworker" />
/**
 * Module worker started by the load worker (grid-build-parallel.ts): builds one z-slab of a
 * uniform grid (@vizstream/grid buildGridSlab) while the load worker builds the other, so a
 * million-atom grid takes both cores. Jobs are answered in order, each with its id; the slab's
 * arrays are transferred back.
 */
import { buildGridSlab } from '@vizstream/grid';
import type { SlabJob, SlabReply } from './grid-slab-protocol.ts';

declare const self: DedicatedWorkerGlobalScope;

self.onmessage = (e: MessageEvent<SlabJob>) => {
  const job = e.data;
  let reply: SlabReply;
  let transfer: Transferable[] = [];
  try {
    const slab = buildGridSlab(job.layout, job.x, job.y, job.z, job.radii, job.k0, job.k1);
    reply = { id: job.id, slab };
    transfer = [slab.cells.buffer, slab.atomIndices.buffer];
  } catch (err) {
    reply = { id: job.id, error: (err as Error).message ?? String(err) };
  }
  self.postMessage(reply, transfer);
};
