/**
 * The physics switch without a page: the session's physics (hand-written or an engine mover),
 * engine demos kept aside and given back, the classic bugs leaving the engine, the address and
 * the `?physics=` parameter.
 */
import { describe, expect, it } from 'vitest';
import { NO_BUGS, PONG_DT, engineDemo } from '../../../src/sim/pong';
import { createEnginePong } from '../../../src/sim/pong/engine';
import { createPongSession } from '../../../src/app/pong/session';
import { addressWithPhysics, demoNote } from '../../../src/app/pong/physics';
import { PONG_SETTINGS, readPongParams } from '../../../src/app/pong/pageConfig';
import { pongSnapshot } from '../../../src/app/pong/snapshot';

const NONE = { down: new Set<string>() };
const make = () => createPongSession({ seed: 9, target: 3, difficulty: 'medium', traceKeep: 5 });

describe('session physics', () => {
  it('starts hand-written; an engine mover moves the ball and state().physics says so', () => {
    const s = make();
    expect(s.physics).toBe('hand-written');
    expect(pongSnapshot(s, false).physics).toBe('hand-written');
    s.start('watch');
    s.setPhysics(createEnginePong().move);
    expect(s.physics).toBe('engine');
    expect(pongSnapshot(s, false).physics).toBe('engine');
    for (let i = 0; i < 400 && s.game.phase !== 'play'; i++) s.tick(NONE, PONG_DT);
    s.tick(NONE, PONG_DT);
    expect(s.game.trace?.method).toBe('engine');
    s.setPhysics(null);
    s.tick(NONE, PONG_DT);
    expect(s.game.trace?.method).toBe('swept');
  });

  it('a classic-bug switch leaves the engine (the bugs are the hand-written rules’)', () => {
    const s = make();
    s.setPhysics(createEnginePong().move);
    s.setBugs({ ...NO_BUGS, discreteStep: true });
    expect(s.physics).toBe('hand-written');
    // And choosing the engine turns the bugs off.
    s.setPhysics(createEnginePong().move);
    expect(Object.values(s.bugs).some(Boolean)).toBe(false);
  });

  it('an engine demo runs on its own engine and ending it gives back the game and its physics', () => {
    const s = make();
    s.start('1p');
    for (let i = 0; i < 50; i++) s.tick(NONE, PONG_DT);
    const before = s.game;
    const d = engineDemo('tunnel', s.game.config);
    s.showEngineDemo(d, createEnginePong(d.engine).move);
    expect([s.physics, s.demo?.name, s.mode]).toEqual(['engine', 'tunnel', '1p']);
    for (let i = 0; i < 12; i++) s.tick(NONE, PONG_DT);
    expect(s.game.score).toEqual([0, 1]); // through the dynamic paddle
    expect(s.endDemo()).toBe(true);
    expect([s.physics, s.demo]).toEqual(['hand-written', null]);
    expect(s.game).toBe(before);
  });

  it('starting a game from inside an engine demo drops the demo’s engine', () => {
    const s = make();
    const d = engineDemo('tunnel', s.game.config);
    s.showEngineDemo(d, createEnginePong(d.engine).move);
    s.start('2p');
    expect(s.physics).toBe('hand-written');
  });
});

describe('physics in the address', () => {
  it('records engine and drops the default, keeping other parameters', () => {
    expect(addressWithPhysics('http://h/pong.html?seed=3', 'engine')).toBe(
      'http://h/pong.html?seed=3&physics=engine',
    );
    expect(addressWithPhysics('http://h/pong.html?physics=engine&seed=3', 'hand-written')).toBe(
      'http://h/pong.html?seed=3',
    );
  });

  it('?physics= reads engine and hand-written; anything else is hand-written with a notice', () => {
    const D = PONG_SETTINGS.defaults;
    expect(readPongParams('?physics=engine', D)).toMatchObject({ physics: 'engine', notice: null });
    expect(readPongParams('', D)).toMatchObject({ physics: 'hand-written', notice: null });
    for (const bad of ['Engine', 'box2d', '', '1']) {
      const p = readPongParams(`?physics=${bad}`, D);
      expect(p.physics).toBe('hand-written');
      expect(p.notice).toMatch(/physics/);
    }
  });

  it('an engine demo’s note carries its why; a classic one only what to watch', () => {
    expect(demoNote({ name: 'speedCap', watch: 'W' })).toMatch(/maxTranslation.*W$/s);
    expect(demoNote({ name: 'discreteStep', watch: 'W' })).toBe('W');
    expect(demoNote(null)).toBeNull();
  });
});
