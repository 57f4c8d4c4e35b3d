/**
 * The built web app: files from `webDist`, and index.html for `/` and for page navigations
 * (GET with Accept: text/html, outside /api, no file extension) so client-side URLs reload.
 */
import express, { Router } from 'express';
import path from 'node:path';

export function staticApp(webDist: string): Router {
  const root = path.resolve(webDist);
  const router = Router();
  router.use(express.static(root, { index: 'index.html', fallthrough: true }));
  router.get(/^(?!\/api(\/|$))[^.]*$/, (req, res, next) => {
    if (!req.accepts('html')) return next();
    res.sendFile(path.join(root, 'index.html'), (err) => {
      if (err) next();
    });
  });
  return router;
}
