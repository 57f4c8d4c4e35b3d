import { describe, expect, it } from 'vitest';
import { MAX_TOPOLOGY_NAME, parseClientMessage, ProtocolError } from '../src/trajectories/protocol.ts';

const open = (extra: Record<string, unknown>) => parseClientMessage(JSON.stringify({ op: 'open', trajectory: 'adk_dims.dcd', ...extra }));

describe('open request: topology', () => {
  it('is null without the field or with null, the name otherwise', () => {
    expect(open({}).op === 'open' && (open({}) as { topology: unknown }).topology).toBeNull();
    expect((open({ topology: null }) as { topology: unknown }).topology).toBeNull();
    expect((open({ topology: 'adk.psf' }) as { topology: unknown }).topology).toBe('adk.psf');
    expect((open({ topology: '2/sub/adk.pdb' }) as { topology: unknown }).topology).toBe('2/sub/adk.pdb');
  });

  it('rejects anything but a non-empty string of bounded length, naming the field', () => {
    for (const bad of ['', 7, true, ['adk.psf'], { name: 'adk.psf' }, 'x'.repeat(MAX_TOPOLOGY_NAME + 1)]) {
      let err: unknown = null;
      try {
        open({ topology: bad });
      } catch (e) {
        err = e;
      }
      expect(err).toBeInstanceOf(ProtocolError);
      expect((err as ProtocolError).message).toMatch(/^open: topology must be a topology file name of 1\.\.1024 characters, got /);
      expect((err as ProtocolError).request).toBe('open');
    }
  });

  it('leaves the other open fields as they were', () => {
    expect(open({ topology: 'adk.psf', format: 1, loop: true })).toMatchObject({ op: 'open', trajectory: 'adk_dims.dcd', topology: 'adk.psf', format: 1, loop: true, color: 'element' });
    expect(() => open({ topo: 'adk.psf' })).toThrow(/unknown field "topo" in open/);
  });
});
