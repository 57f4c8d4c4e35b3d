/**
 * The `vizstream` command line (`pnpm -s vizstream <command>`):
 *
 *   inspect FILE [--json]
 *   inspect TRAJ --top TOPOLOGY [--json]
 *   dump TRAJ --top TOPOLOGY [--frame K] --out FILE [--via-format 1|2 [--max-error E] [--snappy]] [--json]
 *   encode TRAJ --top TOPOLOGY --format 1|2 [--max-error E] [--delta [--key-interval 10]] [--snappy] [--json]
 *   grid FILE [--density 5] [--assembly 1] [--assign bbox|sphere] [--max-atoms N] [--json]
 *   serve --port P --data DIR [--data DIR2] [--host 127.0.0.1] [--web DIR]
 *   dev [--port 5173] [--host 127.0.0.1] [--data DIR ...]
 *   bricks pack FILE --out DIR [--brick 64] [--encoding thesis|u8|u16|native] [--snappy] [--json]
 *   bricks info FILE [--brick 64] [--json]
 *   bricks FILE [--brick 64] [--encoding thesis] [--importance entropy|variance|gradient] [--json]
 *   volume FILE [--json]
 *   surface FILE [--select SEL] [--spacing 0.5] [--iso C] [--sigma 0.5] [--color element] [--index auto|u16|u32|none] [--out FILE] [--json]
 *   snapshot VIEW-URL --out FILE.png [--width 1280] [--height 720]
 *
 * Errors print one line on stderr (`vizstream <command>: <file>:<line>: <what>`), never a stack,
 * and exit non-zero: 2 for usage errors, 1 for everything else.
 */
import { UsageError } from './cli/args.ts';
import { oneLine } from './http-error.ts';

const USAGE = `usage: vizstream <command>
  inspect FILE [--json]                       summary of a structure file
  inspect TRAJ --top TOPOLOGY [--json]        trajectory format, atoms, frames, time step, box of frame 0
  dump TRAJ --top TOPOLOGY [--frame 0] --out FILE [--via-format 1|2 [--max-error E] [--snappy]] [--json]
                                              one frame as raw float32 LE xyz (Å), optionally after a codec round trip
  encode TRAJ --top TOPOLOGY --format 1|2 [--max-error E] [--delta [--key-interval 10]] [--snappy] [--json]
                                              encode + decode every frame: bytes per frame, measured error, MB/s
  grid FILE [--density 5] [--assembly 1] [--assign bbox|sphere] [--max-atoms N] [--json]
                                              uniform-grid statistics
  serve --port P --data DIR [--data DIR2] [--host 127.0.0.1] [--web DIR]
        [--upload-dir DIR] [--cache-dir DIR] [--max-upload-mb N] [--max-expanded-atoms N]
        [--raw-spacing NAME=SX,SY,SZ ...]     (voxel spacing of a raw volume, by file name or id)
                                              API + built web app (apps/web/dist)
  dev [--port 5173] [--host 127.0.0.1] [--data DIR ...]
                                              API + web app through Vite
  bricks pack FILE --out DIR [--brick 32|64|128|256|512] [--encoding thesis|u8|u16|native] [--snappy]
        [--dims XxYxZ --type uint8|int8|uint16|int16|float32 --endian little|big --spacing SX,SY,SZ] [--json]
                                              static brick pyramid of a volume (as /api/volumes serves it)
  bricks info FILE [--brick 64] [--json]      volume dims, levels, bricks, build times
  bricks FILE [--brick 32|64|128|256|512] [--encoding thesis|u8|u16|native] [--importance entropy|variance|gradient] [--json]
                                              levels, bricks per level, raw/Snappy bytes, first 10 by importance
  volume FILE [--dims XxYxZ --type T --endian E --spacing SX,SY,SZ] [--json]
                                              format, dims, type, spacing, origin, min/max/mean
  snapshot VIEW-URL --out FILE.png [--width 1280] [--height 720]
                                              render a view headless (puppeteer-core + Chromium) to a PNG
  surface FILE [--select "ligand"] [--spacing 0.5] [--iso C] [--sigma 0.5] [--color element|chain|residue|bfactor]
        [--index auto|u16|u32|none] [--max-cells N] [--out FILE.bin] [--json]
                                              Gaussian surface of a selection as a mesh message
environment: VIZSTREAM_PDB_MIRROR (default https://files.rcsb.org/download)
`;

type Command = (argv: readonly string[], write: (s: string) => void) => Promise<void>;

/** Commands are loaded on demand: `inspect` does not pay for express, `grid` does not load Vite. */
const COMMANDS: Record<string, () => Promise<Command>> = {
  inspect: async () => (await import('./cli/inspect.ts')).inspectCommand,
  grid: async () => (await import('./cli/grid.ts')).gridCommand,
  serve: async () => (await import('./cli/serve.ts')).serveCommand,
  dev: async () => (await import('./cli/dev.ts')).devCommand,
  bricks: async () => (await import('./volumes/bricks-command.ts')).bricksCommand,
  volume: async () => (await import('./volumes/volume-command.ts')).volumeCommand,
  surface: async () => (await import('./cli/surface.ts')).surfaceCommand,
  snapshot: async () => (await import('./cli/snapshot.ts')).snapshotCommand,
  dump: async () => (await import('./cli/dump.ts')).dumpCommand,
  encode: async () => (await import('./cli/encode.ts')).encodeCommand,
};

async function main(argv: readonly string[]): Promise<number> {
  const [name, ...rest] = argv;
  const write = (s: string) => void process.stdout.write(s);
  if (name === undefined || name === 'help' || name === '--help' || name === '-h') {
    (name === undefined ? process.stderr : process.stdout).write(USAGE);
    return name === undefined ? 2 : 0;
  }
  const load = COMMANDS[name];
  if (load === undefined) {
    process.stderr.write(`vizstream: unknown command "${oneLine(name)}" (try: ${Object.keys(COMMANDS).join(', ')})\n`);
    return 2;
  }
  try {
    const command = await load();
    await command(rest, write);
    return 0;
  } catch (err) {
    const message = oneLine(err instanceof Error ? err.message : String(err));
    process.stderr.write(`vizstream ${name}: ${message}\n`);
    return err instanceof UsageError ? 2 : 1;
  }
}

const code = await main(process.argv.slice(2));
// serve/dev keep running (the server holds the event loop); one-shot commands end here.
if (code !== 0) process.exitCode = code;
