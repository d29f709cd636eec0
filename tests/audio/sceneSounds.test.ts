import { describe, expect, it } from 'vitest';
import { vec2 } from '../../src/physics';
import {
  playCues,
  pongEventSound,
  poolEventSound,
  worksheetEventSound,
} from '../../src/audio/sceneSounds';
import { SilentSoundBank } from '../../src/audio/silentSoundBank';
import type { PongEvent } from '../../src/sim/pong';
import type { PoolEvent } from '../../src/sim/pool';
import type { WorksheetEvent } from '../../src/sim/worksheet';

const field = { width: 16, maxSpeed: 22 };
const table = { minX: 0, maxX: 2.54, refSpeed: 6 };

describe('pongEventSound', () => {
  it('plays a paddle hit louder and higher the faster it is, panned to the paddle', () => {
    const hit = (speed: number, x: number): PongEvent => ({
      type: 'paddle',
      side: x < 0 ? 'left' : 'right',
      face: 'front',
      speed,
      point: vec2(x, 0),
      normal: vec2(1, 0),
      ballSpeed: speed,
    });
    const soft = pongEventSound(hit(4, -8), field);
    const hard = pongEventSound(hit(22, 8), field);
    expect(soft?.name).toBe('paddle');
    expect(soft?.options.pan).toBe(-1);
    expect(hard?.options.pan).toBe(1);
    expect(hard?.options.volume ?? 0).toBeGreaterThan(soft?.options.volume ?? 1);
    expect(hard?.options.rate ?? 0).toBeGreaterThan(soft?.options.rate ?? 2);
  });

  it('maps walls, points and the win, and nothing for a serve', () => {
    const wall: PongEvent = {
      type: 'wall',
      wall: 'top',
      speed: Number.NaN,
      point: vec2(0, 4.5),
      normal: vec2(0, -1),
    };
    const cue = pongEventSound(wall, field);
    expect(cue?.name).toBe('wall');
    expect(Number.isFinite(cue?.options.volume)).toBe(true); // a NaN speed never reaches howler
    expect(pongEventSound({ type: 'score', side: 'right', score: [0, 1] }, field)?.name).toBe(
      'score',
    );
    expect(pongEventSound({ type: 'win', side: 'left', score: [11, 3] }, field)?.name).toBe('win');
    const serve: PongEvent = { type: 'serve', side: 'left', velocity: vec2(5, 1) };
    expect(pongEventSound(serve, field)).toBeNull();
  });
});

describe('poolEventSound', () => {
  const contact = (kind: 'ball' | 'cushion', speedIn: number, x: number): PoolEvent => ({
    type: 'contact',
    kind,
    time: 0,
    a: 0,
    b: 1,
    point: vec2(x, 0.6),
    normal: vec2(1, 0),
    speedIn,
    speedOut: speedIn * 0.9,
    restitution: 0.9,
    addsEnergy: false,
  });

  it('maps ball and cushion contacts with impact-driven volume and pan', () => {
    const ball = poolEventSound(contact('ball', 3, 2.54), table);
    expect(ball?.name).toBe('ball');
    expect(ball?.options.pan).toBe(1);
    expect(poolEventSound(contact('cushion', 3, 0), table)?.name).toBe('cushion');
  });

  it('is silent for resting contacts and NaN speeds', () => {
    expect(poolEventSound(contact('ball', 0.01, 1), table)).toBeNull();
    expect(poolEventSound(contact('ball', Number.NaN, 1), table)).toBeNull();
  });

  it('maps a shot to the cue sound by its speed, and a pocket', () => {
    const shot = poolEventSound({ type: 'shot', velocity: vec2(6, 0) }, table);
    expect(shot?.name).toBe('cue');
    expect(shot?.options.volume).toBeCloseTo(1, 12);
    expect(poolEventSound({ type: 'pocket', id: 3, pocket: 0, time: 0 }, table)?.name).toBe(
      'pocket',
    );
    expect(
      poolEventSound({ type: 'settled', scratch: false, pottedThisShot: 0 }, table),
    ).toBeNull();
  });
});

describe('worksheetEventSound', () => {
  const table = { minX: -10, maxX: 10 };
  const contact = (speedIn: number, x: number): WorksheetEvent => ({
    type: 'contact',
    time: 0,
    wallIndex: 0,
    point: vec2(x, 0),
    normal: vec2(1, 0),
    vi: vec2(-speedIn, 0),
    vf: vec2(speedIn, 0),
    speedIn,
    speedOut: speedIn,
    restitution: 1,
    addsEnergy: false,
  });

  it('plays the cushion for a contact, louder when faster, panned to where it hit', () => {
    const soft = worksheetEventSound(contact(2, -10), table);
    const hard = worksheetEventSound(contact(20, 10), table);
    expect(soft?.name).toBe('cushion');
    expect(soft?.options.pan).toBe(-1);
    expect(hard?.options.pan).toBe(1);
    expect(hard?.options.volume).toBeCloseTo(1, 12);
    expect(soft!.options.volume!).toBeLessThan(hard!.options.volume!);
  });

  it('plays the cue for a shot by its speed, and nothing for a reset or a refusal', () => {
    const shot = worksheetEventSound({ type: 'shot', velocity: vec2(12, 16) }, table);
    expect(shot?.name).toBe('cue');
    expect(shot?.options.volume).toBeCloseTo(1, 12);
    expect(worksheetEventSound({ type: 'reset', reason: 'escaped' }, table)).toBeNull();
    expect(worksheetEventSound({ type: 'refused', reason: 'no' }, table)).toBeNull();
  });
});

describe('playCues', () => {
  it('plays every cue when there are few, in order, skipping nulls', () => {
    const bank = new SilentSoundBank(undefined, 'ready');
    playCues(bank, [{ name: 'wall', options: {} }, null, { name: 'paddle', options: {} }]);
    expect(bank.playedNames()).toEqual(['wall', 'paddle']);
  });

  it('keeps only the loudest when a frame has many contacts', () => {
    const bank = new SilentSoundBank(undefined, 'ready');
    const cues = [0.1, 0.9, 0.3, 0.8, 0.5, 0.2].map((volume) => ({
      name: 'ball' as const,
      options: { volume },
    }));
    playCues(bank, cues, 3);
    expect(bank.plays.map((p) => p.options?.volume)).toEqual([0.9, 0.8, 0.5]);
  });
});
