import { describe, expect, it } from 'vitest';
import { terseLabel } from '../../src/render/overlays/draw';

// On a phone the worksheet's labels with their numbers covered the ball and one another
// (issue 10, item 7); small canvases show the names only.
describe('terseLabel', () => {
  it.each([
    ['vi (5.90, 1.11)', 'vi'],
    ['−vi (-5.90, -1.11)', '−vi'],
    ['normalVec n = (-0.95, 0.32)', 'normalVec n'],
    ['wallVec = b − a = (2.00, 6.00)', 'wallVec = b − a'],
    ['distance 1.86 > r 0.50', 'distance'],
    ['centre (4.00, 0.00)', 'centre'],
    ['2P (-9.95, 3.32)', '2P'],
    ['a  bottom', 'a  bottom'],
    ['tunnelled here', 'tunnelled here'],
    ['0.5 s', '0.5 s'],
  ])('%s → %s', (full, short) => {
    expect(terseLabel(full)).toBe(short);
  });
});
