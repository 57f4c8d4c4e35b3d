/**
 * `GET /api/trajectories` (the topology + trajectory pairs under the data roots) and
 * `GET /api/trajectories/<id>` (one of them). Ids may contain `/`, sent literally or as `%2F`.
 */
import { Router, type Request, type Response } from 'express';
import { HttpError } from '../http-error.ts';
import { unknownTrajectory } from './catalog.ts';
import { serveFrameStream } from './frame-stream.ts';
import type { TrajectoryService } from './service.ts';

/** The trajectory id of the request path (after the router's mount point); '' for none. */
function pathId(req: Request): string {
  const raw = req.path.replace(/^\/+/, '').replace(/\/+$/, '');
  try {
    return raw.split('/').map((p) => decodeURIComponent(p)).join('/');
  } catch {
    throw new HttpError(400, 'malformed percent-encoding in trajectory id');
  }
}

function onlyGet(req: Request, res: Response, methods: string): void {
  if (!methods.split(', ').includes(req.method)) {
    res.set('Allow', methods);
    throw new HttpError(405, `${req.method} is not allowed on ${req.baseUrl}`);
  }
}

/** `GET /api/trajectory-frames/<id>?from=K...`: a chunked stream of frames (frame-stream.ts). */
export function frameStreamRouter(service: TrajectoryService): Router {
  const router = Router();
  router.use(async (req: Request, res: Response) => {
    onlyGet(req, res, 'GET');
    const id = pathId(req);
    if (id === '') throw new HttpError(404, `${req.baseUrl}/<trajectory id>?from=K: no trajectory id`);
    await serveFrameStream(service, id, req, res);
  });
  return router;
}

export function trajectoriesRouter(service: TrajectoryService): Router {
  const router = Router();
  router.use(async (req: Request, res: Response) => {
    onlyGet(req, res, 'GET, HEAD');
    const raw = req.path.replace(/^\/+/, '').replace(/\/+$/, '');
    res.set('Cache-Control', 'no-cache');
    if (raw === '') {
      res.json(await service.list());
      return;
    }
    const id = pathId(req);
    const e = await service.catalog.resolve(id);
    if (e === null) throw unknownTrajectory(id);
    res.json({ id: e.id, topology: e.topology, trajectory: e.trajectory, atoms: e.atoms, frames: e.frames, format: e.format, topologyFormat: e.topologyFormat });
  });
  return router;
}
