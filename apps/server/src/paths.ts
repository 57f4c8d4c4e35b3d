/** Locations in the repository, found from this file (apps/server/src/paths.ts). */
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const REPO_ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../../..');
export const WEB_DIST = path.join(REPO_ROOT, 'apps/web/dist');
export const WEB_VITE_CONFIG = path.join(REPO_ROOT, 'apps/web/vite.config.ts');
export const LOCAL_CACHE = path.join(REPO_ROOT, '.vizstream-cache');
/** The shared data next to the repository (../shared/data), present on development machines. */
export const SHARED_DATA = path.resolve(REPO_ROOT, '../shared/data');
export const FIXTURE_STRUCTURES = path.join(REPO_ROOT, 'fixtures/structures');
