/// <reference lib="webworker" />
/**
 * Module worker started by the load worker (grid-build-parallel.ts): builds one z-slab of a
 * uniform grid (@vizstream/grid buildGridSlab) while the load worker builds the other, so a
 * million-atom grid takes both cores; given the atoms' packed words it packs the slab for the grid
 * renderer as well (@vizstream/render/grid-packing packSlab). Jobs are answered in order, each with its id; the arrays
 * are transferred back. Once its module has run it says so ({ ready: true }); asked to warm up
 * ({ warmup: true }, while the load worker is idle) it runs a small build (grid-build-warmup.ts).
 */
import { buildGridSlab } from '@vizstream/grid';
import { packSlab } from '@vizstream/render/grid-packing';
import type { SlabJob, SlabReply, SlabWarmup, SlabWorkerReady } from './grid-slab-protocol.ts';
import { runSteps, slabBuildWarmupSteps } from './grid-build-warmup.ts';

declare const self: DedicatedWorkerGlobalScope;

self.onmessage = (e: MessageEvent<SlabJob | SlabWarmup>) => {
  if ('warmup' in e.data) {
    runSteps(slabBuildWarmupSteps()); // optimized code for the first large slab (grid-build-warmup.ts)
    return;
  }
  const job = e.data;
  let reply: SlabReply;
  let transfer: Transferable[] = [];
  try {
    const slab = buildGridSlab(job.layout, job.x, job.y, job.z, job.radii, job.k0, job.k1);
    const packed = job.words ? packSlab(slab, job.layout.dims[0] * job.layout.dims[1], job.words) : null;
    reply = { id: job.id, slab, packed };
    transfer = [slab.cells.buffer, slab.atomIndices.buffer];
    if (packed) transfer.push(packed.cells.buffer, packed.spheres.buffer, packed.atomList.buffer);
  } catch (err) {
    reply = { id: job.id, error: (err as Error).message ?? String(err) };
  }
  self.postMessage(reply, transfer);
};

self.postMessage({ ready: true } satisfies SlabWorkerReady);
