/**
 * Starts the real server (built app + API) and a loopback PDB mirror once for the whole suite.
 * The URL reaches the tests through VIZSTREAM_E2E_URL.
 */
import { join } from 'node:path';
import { existsSync, mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { hasSharedData, repoRoot, sharedData, startMirror, startServer } from './server-process.ts';
import { MIRROR_CIF, MIRROR_ID } from './fixtures-inline.ts';
import { LIDC_CT, LIDC_SPACING, writeVolumeFixtures } from './volume-fixtures.ts';
import { LATTICE_FILE, writeLatticeFixture } from './lattice-fixture.ts';

export default async function globalSetup(): Promise<() => Promise<void>> {
  const mirrorDir = mkdtempSync(join(tmpdir(), 'vz-mirror-'));
  writeFileSync(join(mirrorDir, `${MIRROR_ID}.cif`), MIRROR_CIF);
  const mirror = await startMirror(mirrorDir);
  const roots = [join(repoRoot, 'fixtures', 'structures')];
  // A 213,696-atom assembly in a 120 kB file: the page's two-thread grid build without ../shared.
  const latticeDir = mkdtempSync(join(tmpdir(), 'vz-lattice-'));
  writeLatticeFixture(join(latticeDir, LATTICE_FILE));
  roots.push(latticeDir);
  if (hasSharedData) roots.push(join(sharedData, 'structures'));
  else console.warn(`e2e: ${sharedData} is absent; tests that need the shared structures are skipped`);
  if (existsSync(join(sharedData, 'trajectories'))) roots.push(join(sharedData, 'trajectories'));
  else console.warn(`e2e: ${join(sharedData, 'trajectories')} is absent; the trajectory tests are skipped`);
  if (existsSync(join(sharedData, 'volumes'))) roots.push(join(sharedData, 'volumes'));
  else console.warn(`e2e: ${join(sharedData, 'volumes')} is absent; the shared-volume tests are skipped`);
  const volumeDir = mkdtempSync(join(tmpdir(), 'vz-volumes-'));
  writeVolumeFixtures(volumeDir);
  roots.push(volumeDir);
  // The chest CT's voxel size (its raw file carries none): see ../shared/data/README.md.
  const server = await startServer(roots, { VIZSTREAM_PDB_MIRROR: mirror.url }, 60_000, ['--raw-spacing', `${LIDC_CT}=${LIDC_SPACING.join(',')}`]);
  process.env.VIZSTREAM_E2E_URL = server.url;
  return async () => {
    await server.stop();
    await new Promise<void>((ok) => mirror.server.close(() => ok()));
  };
}
