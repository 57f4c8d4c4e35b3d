import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { memoryByteSource, openGroFrames, openPdbModels, openTrajectory, groTitleTimes, type ByteSource } from '../../src/trajectory/index.ts';
import { scanLines } from '../../src/trajectory/text-lines.ts';
import { boxParameters, expectFrameError, rng } from './helpers.ts';

const enc = (s: string): Uint8Array => new TextEncoder().encode(s);

function pdbAtom(serial: number, name: string, x: number, y: number, z: number, het = false): string {
  const rec = het ? 'HETATM' : 'ATOM  ';
  return `${rec}${String(serial).padStart(5)} ${name.padEnd(4)} ALA A${'1'.padStart(4)}    ${x.toFixed(3).padStart(8)}${y.toFixed(3).padStart(8)}${z.toFixed(3).padStart(8)}  1.00  0.00           C`;
}

function pdbModels(coords: number[][][], opts: { cryst?: string; endmdlLast?: boolean } = {}): string {
  const lines = ['HEADER    TEST', 'REMARK 210  SPECTROMETER MODEL : X'];
  if (opts.cryst) lines.push(opts.cryst);
  coords.forEach((model, m) => {
    lines.push(`MODEL     ${String(m + 1).padStart(4)}`);
    model.forEach((p, i) => lines.push(pdbAtom(i + 1, 'CA', p[0]!, p[1]!, p[2]!, i === model.length - 1)));
    if (m < coords.length - 1 || opts.endmdlLast !== false) lines.push('ENDMDL');
  });
  if (opts.endmdlLast !== false) lines.push('END');
  return lines.join('\n') + '\n';
}

function randomModels(nmodels: number, natoms: number, seed: number): number[][][] {
  const r = rng(seed);
  return Array.from({ length: nmodels }, () => Array.from({ length: natoms }, () => [0, 1, 2].map(() => Math.round((r() - 0.5) * 2e5) / 1000)));
}

describe('multi-model PDB', () => {
  it('reads each MODEL as a frame, CRYST1 as the box', async () => {
    const models = randomModels(3, 4, 1);
    const cryst = 'CRYST1   40.000   50.000   60.000  90.00  90.00 120.00 P 1           1';
    const r = await openPdbModels(memoryByteSource(enc(pdbModels(models, { cryst }))), 'm.pdb');
    expect(r.atomCount).toBe(4);
    expect(r.frameCount).toBe(3);
    for (const i of [2, 0, 1]) {
      const f = await r.readFrame(i);
      expect(Array.from(f.positions)).toEqual(models[i]!.flat().map((v) => Math.fround(v)));
      const p = boxParameters(f.box!);
      [40, 50, 60, 90, 90, 120].forEach((v, k) => expect(p[k]).toBeCloseTo(v, 9));
    }
  });

  it('reads a file without MODEL records as one frame and ignores the 1 Å placeholder cell', async () => {
    const m = randomModels(1, 5, 2)[0]!;
    const text = ['CRYST1    1.000    1.000    1.000  90.00  90.00  90.00 P 1           1', ...m.map((p, i) => pdbAtom(i + 1, 'N', p[0]!, p[1]!, p[2]!)), 'END', ''].join('\r\n');
    const r = await openTrajectory(memoryByteSource(enc(text)), 'one.pdb');
    expect(r.frameCount).toBe(1);
    const f = await r.readFrame(0);
    expect(f.box).toBeNull();
    expect(Array.from(f.positions)).toEqual(m.flat().map((v) => Math.fround(v)));
  });

  it('leaves a model without ENDMDL out of the count and names it on read', async () => {
    const models = randomModels(3, 4, 3);
    const text = pdbModels(models, { endmdlLast: false });
    const r = await openPdbModels(memoryByteSource(enc(text)), 'cut.pdb');
    expect(r.frameCount).toBe(2);
    await r.readFrame(1);
    await expectFrameError(r.readFrame(2), { file: 'cut.pdb', frame: 2, byteOffset: text.lastIndexOf('MODEL'), match: /ENDMDL expected/ });
  });

  it('reports an unreadable coordinate and a model of another size on their frames only', async () => {
    const models = randomModels(3, 4, 4);
    let text = pdbModels(models);
    const line = pdbAtom(2, 'CA', models[1]![1]![0]!, models[1]![1]![1]!, models[1]![1]![2]!);
    const at = text.indexOf(line, text.indexOf('MODEL        2'));
    text = text.slice(0, at + 38) + '  xx.yyy' + text.slice(at + 46);
    const r = await openPdbModels(memoryByteSource(enc(text)), 'bad.pdb');
    await expectFrameError(r.readFrame(1), { file: 'bad.pdb', frame: 1, byteOffset: at, match: /y coordinate in columns 39-46 expected, found "  xx.yyy"/ });
    await r.readFrame(2);

    const short = pdbModels([models[0]!, models[1]!.slice(0, 3), models[2]!]);
    const r2 = await openPdbModels(memoryByteSource(enc(short)), 'short.pdb');
    expect(r2.frameCount).toBe(3);
    await expectFrameError(r2.readFrame(1), { file: 'short.pdb', frame: 1, match: /4 atoms \(as the first\) expected, found 3/ });
    expect(Array.from((await r2.readFrame(2)).positions)).toEqual(models[2]!.flat().map((v) => Math.fround(v)));
  });
});

function groFrame(title: string, coords: number[][], boxLine: string, width = 8): string {
  const dec = width - 5;
  const lines = [title, String(coords.length).padStart(5)];
  coords.forEach((p, i) => lines.push(`${'1'.padStart(5)}${'SOL'.padEnd(5)}${'OW'.padStart(5)}${String(i + 1).padStart(5)}${p.map((v) => v.toFixed(dec).padStart(width)).join('')}`));
  lines.push(boxLine);
  return lines.join('\n') + '\n';
}

describe('multi-frame GRO', () => {
  const r0 = rng(5);
  const coords = Array.from({ length: 4 }, () => Array.from({ length: 6 }, () => [0, 1, 2].map(() => Math.round(r0() * 5000) / 1000)));

  it('reads frames, times, steps and triclinic boxes', async () => {
    const text = coords
      .map((c, i) => groFrame(`Water t= ${(i * 2.5).toFixed(5)} step= ${i * 1250}`, c, i === 3 ? '   3.00000   4.00000   5.00000   0.00000   0.00000   1.00000   0.00000   0.50000   2.00000' : '   3.00000   4.00000   5.00000'))
      .join('');
    const r = await openGroFrames(memoryByteSource(enc(text)), 'w.gro');
    expect(r.atomCount).toBe(6);
    expect(r.frameCount).toBe(4);
    expect(r.timestep).toBe(2.5);
    const f3 = await r.readFrame(3);
    expect(f3.time).toBe(7.5);
    expect(f3.step).toBe(3750);
    expect(Array.from(f3.positions)).toEqual(coords[3]!.flat().map((v) => Math.fround(v * 10)));
    // v1(x) v2(y) v3(z) v1(y) v1(z) v2(x) v2(z) v3(x) v3(y)
    expect(Array.from(f3.box!)).toEqual([30, 0, 0, 10, 40, 0, 5, 20, 50]);
    expect(Array.from((await r.readFrame(0)).box!)).toEqual([30, 0, 0, 0, 40, 0, 0, 0, 50]);
  });

  it('reads higher-precision fields (width from the decimal points)', async () => {
    const text = groFrame('hi-res', coords[0]!, '   3.0   3.0   3.0', 10);
    const f = await (await openTrajectory(memoryByteSource(enc(text)), 'h.gro')).readFrame(0);
    expect(Array.from(f.positions)).toEqual(coords[0]!.flat().map((v) => Math.fround(v * 10)));
  });

  it('reports a truncated last frame and a bad line on their frames only', async () => {
    const full = coords.map((c, i) => groFrame(`t= ${i}`, c, '   3.0   3.0   3.0')).join('');
    const third = full.indexOf('t= 2');
    const cut = full.slice(0, full.indexOf('\n', third + 40) + 1);
    const r = await openGroFrames(memoryByteSource(enc(cut)), 'cut.gro');
    expect(r.frameCount).toBe(2);
    await r.readFrame(1);
    await expectFrameError(r.readFrame(2), { file: 'cut.gro', frame: 2, byteOffset: third, match: /truncated frame: 9 lines expected, found 3/ });

    const lines = full.split('\n');
    lines[9 + 4] = lines[9 + 4]!.slice(0, 28) + '  x.yyy' + lines[9 + 4]!.slice(35);
    const bad = lines.join('\n');
    const rb = await openGroFrames(memoryByteSource(enc(bad)), 'bad.gro');
    expect(rb.frameCount).toBe(4);
    await expectFrameError(rb.readFrame(1), { file: 'bad.gro', frame: 1, byteOffset: bad.indexOf(lines[13]!), match: /y coordinate of atom 3/ });
    await rb.readFrame(2);
  });

  it('parses "t=" and "step=" from titles', () => {
    expect(groTitleTimes('Protein in water t=  10.00000 step= 5000')).toEqual({ time: 10, step: 5000 });
    expect(groTitleTimes('no time here')).toEqual({});
  });
});

describe('chunked line scanning', () => {
  it('yields the same lines and offsets for any chunk size (property)', async () => {
    await fc.assert(
      fc.asyncProperty(fc.array(fc.stringMatching(/^[a-z ]{0,12}$/), { maxLength: 30 }), fc.integer({ min: 1, max: 17 }), fc.boolean(), fc.boolean(), async (lines, chunk, crlf, finalNewline) => {
        const nl = crlf ? '\r\n' : '\n';
        const text = lines.join(nl) + (finalNewline && lines.length ? nl : '');
        const bytes = enc(text);
        const seen: [string, number][] = [];
        const src: ByteSource = memoryByteSource(bytes);
        await scanLines(src, (buf, s, e, off) => void seen.push([new TextDecoder().decode(buf.subarray(s, e)), off]), chunk);
        const want: [string, number][] = [];
        let off = 0;
        // A line is text followed by a newline, or non-empty text at the end of the file.
        const parts = text.split(nl);
        if (parts[parts.length - 1] === '') parts.pop();
        for (const p of parts) {
          want.push([p, off]);
          off += p.length + nl.length;
        }
        expect(seen).toEqual(want);
      }),
      { numRuns: 200 },
    );
  });
});
