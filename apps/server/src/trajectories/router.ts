/**
 * `GET /api/trajectories` (the topology + trajectory pairs under the data roots) and
 * `GET /api/trajectories/<id>` (one of them). Ids may contain `/`, sent literally or as `%2F`.
 */
import { Router, type Request, type Response } from 'express';
import { HttpError } from '../http-error.ts';
import { unknownTrajectory } from './catalog.ts';
import type { TrajectoryService } from './service.ts';

export function trajectoriesRouter(service: TrajectoryService): Router {
  const router = Router();
  router.use(async (req: Request, res: Response) => {
    if (req.method !== 'GET' && req.method !== 'HEAD') {
      res.set('Allow', 'GET, HEAD');
      throw new HttpError(405, `${req.method} is not allowed on ${req.baseUrl}`);
    }
    const raw = req.path.replace(/^\/+/, '').replace(/\/+$/, '');
    res.set('Cache-Control', 'no-cache');
    if (raw === '') {
      res.json(await service.list());
      return;
    }
    let id: string;
    try {
      id = raw.split('/').map((p) => decodeURIComponent(p)).join('/');
    } catch {
      throw new HttpError(400, 'malformed percent-encoding in trajectory id');
    }
    const e = await service.catalog.resolve(id);
    if (e === null) throw unknownTrajectory(id);
    res.json({ id: e.id, topology: e.topology, trajectory: e.trajectory, atoms: e.atoms, frames: e.frames, format: e.format, topologyFormat: e.topologyFormat });
  });
  return router;
}
