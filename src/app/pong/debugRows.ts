/** The debugger's side-panel text as plain data (tested in node; debugPanel.ts puts it on the page). */
import {
  BUG_INFO,
  BUG_NAMES,
  type BugName,
  type PongBugs,
  type PongState,
  PONG_DT,
  ENGINE_DEMO_INFO,
  ENGINE_DEMO_NAMES,
  type EngineDemoName,
  describePongModel,
} from '../../sim/pong';
import type { Physics } from './session';
import { fmt, fmtVec } from '../../render/overlays/draw';

/** "The maths, live": name → value rows for the ball, the last contact and the step. */
export function numberRows(game: PongState, bugs: PongBugs, paused: boolean): [string, string][] {
  const b = game.ball;
  const c = game.lastContact;
  const speed = Math.hypot(b.velocity.x, b.velocity.y);
  const gap = game.config.paddleWidth + 2 * b.radius;
  const method = game.trace?.method ?? (Object.values(bugs).some(Boolean) ? 'discrete' : 'swept');
  return [
    ['method', `${method}, ${game.phase}${paused ? ' (paused)' : ''}`],
    ['ball p', fmtVec(b.position)],
    ['ball v', fmtVec(b.velocity)],
    ['|v|', `${fmt(speed)} (cap ${fmt(game.config.maxSpeed, 0)})`],
    ['step |v|·dt', `${fmt(speed * PONG_DT, 3)} vs w + 2r ${fmt(gap)}`],
    ['last hit', c ? `${c.kind} ${c.target}${c.face ? ` (${c.face})` : ''}` : '—'],
    ['contact', c ? fmtVec(c.point) : '—'],
    ['normal n', c ? fmtVec(c.normal) : '—'],
    ['speed in', c ? `−v·n = ${fmt(c.speed)}` : '—'],
    ['v before', c ? fmtVec(c.velocityBefore) : '—'],
    ['v after', c ? fmtVec(c.velocityAfter) : '—'],
    ['rally', `${game.rally} hits · ${game.trace?.contacts.length ?? 0} contacts this step`],
  ];
}

/** "What goes wrong": one line per classic bug, marked when on. */
export function bugRows(
  bugs: PongBugs,
): readonly Readonly<{ name: BugName; on: boolean; title: string; why: string }>[] {
  return BUG_NAMES.map((name) => ({
    name,
    on: bugs[name],
    title: `${BUG_INFO[name].label}${bugs[name] ? ' (on)' : ''}: `,
    why: BUG_INFO[name].why,
  }));
}

/** "What goes wrong" under the engine: one line per engine effect (src/sim/pong/engineDemos.ts). */
export function engineRows(): readonly Readonly<{
  name: EngineDemoName;
  title: string;
  why: string;
}>[] {
  return ENGINE_DEMO_NAMES.map((name) => ({
    name,
    title: `Engine — ${ENGINE_DEMO_INFO[name].label}: `,
    why: ENGINE_DEMO_INFO[name].why,
  }));
}

/** The model panel's sections, title → items. */
export function modelSections(
  game: PongState,
  physics: Physics = 'hand-written',
): readonly (readonly [string, readonly string[]])[] {
  const m = describePongModel(game.config, physics);
  return [
    ['Shapes', m.shapes],
    ['Method', [m.method]],
    ['Effects', m.effects],
    ['Not modelled', m.notModelled],
    ['Units', [m.units]],
  ];
}
