import { describe, expect, it } from 'vitest';
import { parseTrajectoryLink, trajectoryToSearch } from '../src/trajectory-url.ts';

describe('trajectory link', () => {
  it('reads trajectory, top, mode, frame and tformat', () => {
    expect(parseTrajectoryLink('?trajectory=2%2Fadk_dims.dcd&top=adk.psf&mode=wire-speed&frame=7&tformat=1')).toEqual({
      link: { trajectory: '2/adk_dims.dcd', top: 'adk.psf', mode: 'wire-speed', frame: 7, format: 1 },
      problems: [],
    });
  });

  it('defaults: the server pairing, every frame, frame 0, format 2', () => {
    expect(parseTrajectoryLink('?trajectory=md.xtc')).toEqual({ link: { trajectory: 'md.xtc', top: null, mode: 'every-frame', frame: 0, format: 2 }, problems: [] });
    expect(parseTrajectoryLink('?structure=1crn')).toBeNull();
    expect(parseTrajectoryLink('?trajectory=%20')).toBeNull();
  });

  it('names each bad parameter and falls back to its default', () => {
    const p = parseTrajectoryLink('?trajectory=md.xtc&mode=fast&frame=-3&tformat=9&top=')!;
    expect(p.link).toEqual({ trajectory: 'md.xtc', top: null, mode: 'every-frame', frame: 0, format: 2 });
    expect(p.problems).toHaveLength(4);
    expect(p.problems.join('\n')).toMatch(/mode=fast is not a playback mode \(every-frame or wire-speed\)/);
    expect(p.problems.join('\n')).toMatch(/frame=-3/);
    expect(p.problems.join('\n')).toMatch(/tformat=9/);
    expect(p.problems.join('\n')).toMatch(/top= is empty/);
  });

  it('writes mode always and top only when given, keeping other parameters', () => {
    const s = trajectoryToSearch({ trajectory: 'adk_dims.dcd', top: 'adk.psf', mode: 'wire-speed', frame: 3, format: 2 }, '?camera=abc&mode=every-frame&top=x');
    expect(new URLSearchParams(s).get('camera')).toBe('abc');
    expect(parseTrajectoryLink(s)!.link).toEqual({ trajectory: 'adk_dims.dcd', top: 'adk.psf', mode: 'wire-speed', frame: 3, format: 2 });
    const noTop = trajectoryToSearch({ trajectory: 'adk_dims.dcd', top: null, mode: 'every-frame', frame: 0, format: 1 }, '?top=old');
    expect(new URLSearchParams(noTop).has('top')).toBe(false);
    expect(new URLSearchParams(noTop).get('mode')).toBe('every-frame');
    expect(trajectoryToSearch(null, '?trajectory=a&top=b&mode=wire-speed&frame=1&tformat=2&camera=c')).toBe('?camera=c');
  });
});
