/**
 * The HTTP app (express 5): the structure and volume APIs, uploads, and the web app (static files or a
 * frontend middleware such as Vite's). Every error is JSON `{ error }` with a proper status;
 * a failing request never affects the others. API reference: docs/architecture.md, apps/server/README.md.
 */
import express, { type Express } from 'express';
import type { AppConfig } from './config.ts';
import { HttpError, jsonErrorHandler } from './http-error.ts';
import { Library } from './library.ts';
import { structuresRouter } from './routes/structures.ts';
import { uploadRouter } from './routes/upload.ts';
import { staticApp } from './static-app.ts';
import { FRAME_STREAM_PATH } from './trajectories/frame-stream.ts';
import { frameStreamRouter, trajectoriesRouter } from './trajectories/router.ts';
import { TrajectoryService } from './trajectories/service.ts';
import type { VolumeConfig } from './volumes/volume-config.ts';
import { VolumeLibrary } from './volumes/volume-library.ts';
import { volumesRouter } from './volumes/volumes-router.ts';

export type { AppConfig } from './config.ts';

export function createApp(
  config: AppConfig & VolumeConfig,
): Express & { locals: { library: Library; volumes: VolumeLibrary; trajectories: TrajectoryService } } {
  const library = new Library(config);
  // Trajectory service: pass app.locals.trajectories to attachTrajectorySockets(server, ...) (trajectories/socket.ts).
  const trajectories = new TrajectoryService(config.dataRoots, config.trajectories, config.log);
  const volumes = new VolumeLibrary(config.dataRoots, config);
  const app = express();
  app.set('x-powered-by', false);
  app.locals.library = library;
  app.locals.trajectories = trajectories;
  app.locals.volumes = volumes;

  app.use('/api/structures', structuresRouter(library));
  app.use('/api/upload', uploadRouter(library, config.maxUploadBytes));
  app.use('/api/trajectories', trajectoriesRouter(trajectories));
  app.use(FRAME_STREAM_PATH, frameStreamRouter(trajectories));
  app.use('/api/volumes', volumesRouter(volumes));
  app.use('/api', (req) => {
    throw new HttpError(404, `no API route ${req.method} ${req.originalUrl.split('?')[0]}`);
  });

  if (config.frontend) app.use(config.frontend);
  else if (config.webDist) app.use(staticApp(config.webDist));

  app.use((req) => {
    throw new HttpError(404, `not found: ${req.method} ${req.originalUrl.split('?')[0]}`);
  });
  app.use(jsonErrorHandler({ maxUploadBytes: config.maxUploadBytes, log: config.log }));
  return app as Express & { locals: { library: Library; volumes: VolumeLibrary; trajectories: TrajectoryService } };
}
