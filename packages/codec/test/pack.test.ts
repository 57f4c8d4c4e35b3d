/**
 * Packs the package with `pnpm pack` (prepack builds dist with tsc, publishConfig rewrites the
 * exports), installs the tarball into an empty directory with npm (snappyjs from the registry)
 * and runs the README's Node example there with plain Node.
 */
import { afterAll, describe, expect, it } from 'vitest';
import { decodeUtf8 } from '../src/bytes.ts';
import { childProcess, fs, nodeProcess, os, packageDir } from './helpers.ts';

const work = fs.mkdtempSync(os.tmpdir() + '/vizstream-codec-pack-');
afterAll(() => fs.rmSync(work, { recursive: true, force: true }));
const skip = nodeProcess.env.VIZSTREAM_SKIP_PACK_TEST === '1';

describe.skipIf(skip)('packed package', () => {
  it('packs, installs into an empty directory and runs the README example in plain Node', () => {
    const run = (file: string, args: string[], cwd: string) => childProcess.execFileSync(file, args, { cwd, encoding: 'utf8', timeout: 240_000, stdio: ['ignore', 'pipe', 'pipe'] });
    run('pnpm', ['pack', '--pack-destination', work], packageDir);
    const tgz = fs.readdirSync(work).find((f) => f.endsWith('.tgz'));
    expect(tgz).toMatch(/^vizstream-codec-\d+\.\d+\.\d+\.tgz$/);
    const listing = run('tar', ['-tzf', work + '/' + tgz], work);
    expect(listing).toContain('package/dist/index.js');
    expect(listing).toContain('package/dist/index.d.ts');
    expect(listing).toContain('package/README.md');
    expect(listing).toContain('package/CHANGELOG.md');
    expect(listing).not.toContain('package/src/');
    expect(listing).not.toContain('package/test/');

    const appDir = fs.mkdtempSync(work + '/app-');
    fs.writeFileSync(appDir + '/package.json', JSON.stringify({ name: 'codec-consumer', private: true, type: 'module' }));
    run('npm', ['install', '--no-audit', '--no-fund', '--loglevel=error', work + '/' + tgz], appDir);
    const pkg = JSON.parse(decodeUtf8(fs.readFileSync(appDir + '/node_modules/@vizstream/codec/package.json')));
    expect(pkg.exports['.'].import).toBe('./dist/index.js');
    expect(pkg.dependencies).toEqual({ snappyjs: '^0.7.0' });

    const readme = decodeUtf8(fs.readFileSync(packageDir + '/README.md'));
    const m = /<!-- example:node -->\s*```js\n([\s\S]*?)```/.exec(readme);
    expect(m).not.toBeNull();
    const example = m![1]!;
    expect(example.trim().split('\n').length).toBeLessThanOrEqual(11);
    fs.writeFileSync(appDir + '/example.mjs', example);
    const out = run('node', ['example.mjs'], appDir);
    expect(out).toMatch(/^quantize-u16 > delta > zigzag-varint > snappy \d+ bytes 1\.600\n$/);
  }, 300_000);
});

