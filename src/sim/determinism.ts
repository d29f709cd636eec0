/**
 * Determinism checks: run a scene from a seed with fixed inputs and hash its final state. The same
 * seed and inputs must give the same hash on every run, in node and in the browser alike — the
 * rules use no clock, no Math.random and no iteration-order-dependent containers.
 */
import { atan2Det, cosDet, sinDet } from '../physics';
import { createAiMatch, stepAiMatch } from './pong';
import { applyPoolAction, isSettled, rackBreak, stepTable } from './pool';

/**
 * FNV-1a (32-bit, Fowler–Noll–Vo) over the JSON text of `value`, as 8 hex digits. JSON writes each
 * number as the shortest text that reads back to the same double, so equal hashes mean
 * bit-equal states.
 */
export function hashState(value: unknown): string {
  const text = JSON.stringify(value);
  let h = 0x811c9dc5;
  for (let i = 0; i < text.length; i++) {
    h ^= text.charCodeAt(i);
    h = Math.imul(h, 0x01000193) >>> 0;
  }
  return h.toString(16).padStart(8, '0');
}

/** A hard-vs-hard AI Pong match for `steps` fixed steps of 1/120 s; the hash of its final state. */
export function pongDeterminism(seed: number, steps: number): string {
  let match = createAiMatch(seed);
  for (let i = 0; i < steps; i++) match = stepAiMatch(match, 1 / 120).match;
  return hashState(match);
}

/**
 * Pool breaks from a seed: each break shot at a seed-chosen angle and speed, stepped until the
 * table settles (or `maxSteps`), then re-racked; the hash of every break's final balls.
 */
export function poolDeterminism(seed: number, breaks: number, maxSteps = 3000): string {
  const finals: unknown[] = [];
  for (let k = 0; k < breaks; k++) {
    let state = rackBreak({ seed: seed + k });
    const angle = ((seed * 7 + k * 13) % 11) - 5; // degrees, −5 … 5
    const speed = 6 + ((seed + k) % 5); // m/s
    const rad = (angle * Math.PI) / 180;
    const cue = state.balls.find((b) => b.id === 0)!;
    const apex = state.balls.find((b) => b.id === 1)!;
    const dx = apex.position.x - cue.position.x;
    const dy = apex.position.y - cue.position.y;
    const len = Math.hypot(dx, dy);
    const dir = {
      x: (dx * cosDet(rad) - dy * sinDet(rad)) / len,
      y: (dx * sinDet(rad) + dy * cosDet(rad)) / len,
    };
    state = applyPoolAction(state, {
      type: 'shoot',
      velocity: { x: dir.x * speed, y: dir.y * speed },
    }).state;
    for (let i = 0; i < maxSteps && !(i > 0 && isSettled(state)); i++) {
      state = stepTable(state).state;
    }
    finals.push(state.balls);
  }
  return hashState(finals);
}

/** The hash of sinDet, cosDet and atan2Det over `n` spread inputs: equal on every engine. */
export function trigDigest(n: number): string {
  const out: number[] = [];
  for (let i = 0; i < n; i++) {
    const x = -20 + (40 * i) / n + 1e-7 * (i % 13);
    out.push(sinDet(x), cosDet(x), atan2Det(x, 3 - (i % 7)));
  }
  return hashState(out);
}
