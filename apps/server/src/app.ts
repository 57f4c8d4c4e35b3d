/**
 * The HTTP app (express 5): the structure API, uploads, and the web app (static files or a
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

export type { AppConfig } from './config.ts';

export function createApp(config: AppConfig): Express & { locals: { library: Library } } {
  const library = new Library(config);
  const app = express();
  app.set('x-powered-by', false);
  app.locals.library = library;

  app.use('/api/structures', structuresRouter(library));
  app.use('/api/upload', uploadRouter(library, config.maxUploadBytes));
  app.use('/api', (req) => {
    throw new HttpError(404, `no API route ${req.method} ${req.originalUrl.split('?')[0]}`);
  });

  if (config.frontend) app.use(config.frontend);
  else if (config.webDist) app.use(staticApp(config.webDist));

  app.use((req) => {
    throw new HttpError(404, `not found: ${req.method} ${req.originalUrl.split('?')[0]}`);
  });
  app.use(jsonErrorHandler({ maxUploadBytes: config.maxUploadBytes, log: config.log }));
  return app as Express & { locals: { library: Library } };
}
