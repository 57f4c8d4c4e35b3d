// The page's test API, typed from the web app's own declaration so tests and app cannot drift apart.
import type {} from '../apps/web/src/vizstream-global.ts';
