/**
 * The catalogue of typical wrong answers, as students write them: each is a whole function with
 * one mistake, and the hint that must name that mistake (catalogue.test.ts checks that each
 * fails, never passes, and that one of its failing cases' hints matches its own pattern, which no
 * other entry of the same exercise shares).
 */
import type { Exercise } from '../../src/student/exercises';

export type WrongAnswer = Readonly<{
  exercise: Exercise;
  mistake: string;
  source: string;
  hint: RegExp;
}>;

const boundary = (
  top: string,
  bottom: string,
  extra = '',
) => `function handleBoundaryCollision(ball, bounds) {
  const position = { x: ball.position.x, y: ball.position.y };
  const velocity = { x: ball.velocity.x, y: ball.velocity.y };
  const r = ball.radius;
  if (${top}
  } else if (${bottom}
  }${extra}
  return { position, velocity };
}`;
const TOP =
  'position.y + r >= bounds.max.y) {\n    position.y = bounds.max.y - r;\n    velocity.y = -velocity.y;';
const BOTTOM =
  'position.y - r <= bounds.min.y) {\n    position.y = bounds.min.y + r;\n    velocity.y = -velocity.y;';

const order = (body: string) => `function fixedUpdate(ball, bounds, dt) {\n${body}\n}`;
const wall = (body: string) =>
  `function wallVector(wall) {\n  const a = wall.a, b = wall.b;\n  ${body}\n}`;
const normal = (body: string) => `function normalVector(wall) {
  const w = { x: wall.b.x - wall.a.x, y: wall.b.y - wall.a.y };
  const len = Math.hypot(w.x, w.y);
  ${body}
}`;
const colliding = (
  distance: string,
  test = 'd <= ball.radius',
) => `function isCollidingWith(ball, wall) {
  const w = new Vector2(wall.b.x - wall.a.x, wall.b.y - wall.a.y);
  const n = Vector2.Perpendicular(w).normalized;
  const c = new Vector2((wall.a.x + wall.b.x) / 2, (wall.a.y + wall.b.y) / 2);
  const p = Vector2.from(ball.position);
  const d = ${distance};
  return ${test};
}`;
const LINE_D = 'Math.abs(Vector2.Dot(p.minus(c), n))';
const response = (body: string) => `function collisionResponse(vi, wall) {
  const w = new Vector2(wall.b.x - wall.a.x, wall.b.y - wall.a.y);
  const n = Vector2.Perpendicular(w).normalized;
  const P = Vector2.Project(Vector2.from(vi).negated(), n);
  ${body}
}`;

export const CATALOGUE: readonly WrongAnswer[] = [
  // Pong's HandleBoundaryCollision (Part 2, Q3a)
  {
    exercise: 'boundary',
    mistake: 'velocity not flipped',
    source: boundary(
      'position.y + r >= bounds.max.y) {\n    position.y = bounds.max.y - r;',
      BOTTOM,
    ),
    hint: /put back but its velocity is unchanged/,
  },
  {
    exercise: 'boundary',
    mistake: '`>` for `>=`',
    source: boundary(TOP.replace('>=', '>'), BOTTOM.replace('<=', '<')),
    hint: /`>` for `>=`/,
  },
  {
    exercise: 'boundary',
    mistake: 'flips velocity.x (wrong axis)',
    source: boundary(
      TOP.replace('velocity.y = -velocity.y', 'velocity.x = -velocity.x'),
      BOTTOM.replace('velocity.y = -velocity.y', 'velocity.x = -velocity.x'),
    ),
    hint: /you flipped velocity\.x/,
  },
  {
    exercise: 'boundary',
    mistake: 'flips both axes',
    source: boundary(TOP + ' velocity.x = -velocity.x;', BOTTOM + ' velocity.x = -velocity.x;'),
    hint: /velocity\.x flipped too/,
  },
  {
    exercise: 'boundary',
    mistake: 'no position correction',
    source: boundary(
      'position.y + r >= bounds.max.y) {\n    velocity.y = -velocity.y;',
      'position.y - r <= bounds.min.y) {\n    velocity.y = -velocity.y;',
    ),
    hint: /left inside the wall/,
  },
  {
    exercise: 'boundary',
    mistake: 'correction on the wrong side (max + r)',
    source: boundary(
      TOP.replace('bounds.max.y - r', 'bounds.max.y + r'),
      BOTTOM.replace('bounds.min.y + r', 'bounds.min.y - r'),
    ),
    hint: /Sign: the centre is put past the wall/,
  },
  {
    exercise: 'boundary',
    mistake: 'radius ignored in the test',
    source: boundary(
      TOP.replace('position.y + r >= ', 'position.y >= '),
      BOTTOM.replace('position.y - r <= ', 'position.y <= '),
    ),
    hint: /test the edge, y [+−] radius, not y/,
  },
  {
    exercise: 'boundary',
    mistake: 'radius ignored in the correction',
    source: boundary(
      TOP.replace('bounds.max.y - r', 'bounds.max.y'),
      BOTTOM.replace('bounds.min.y + r', 'bounds.min.y'),
    ),
    hint: /edge, not its centre, should touch/,
  },
  {
    exercise: 'boundary',
    mistake: 'bounces off the goals too',
    source: boundary(
      TOP,
      BOTTOM,
      '\n  if (Math.abs(position.x) + r >= bounds.max.x) velocity.x = -velocity.x;',
    ),
    hint: /edges are goals/,
  },
  {
    exercise: 'boundary',
    mistake: 'the bottom wall not checked',
    source: boundary(TOP, 'false) {'),
    hint: /is the bottom wall checked\?/,
  },
  {
    exercise: 'boundary',
    mistake: 'the bottom wall puts the ball at the top',
    source: boundary(TOP, BOTTOM.replace('bounds.min.y + r', 'bounds.max.y - r')),
    hint: /put the ball at the other wall/,
  },
  // FixedUpdate (Part 2, Q3c)
  {
    exercise: 'updateOrder',
    mistake: 'check, then move (the Q3c bug)',
    source: order(
      '  ball = handleBoundaryCollision(ball, bounds);\n  ball = moveBall(ball, dt);\n  return ball;',
    ),
    hint: /moved after the check|checks, then moves/,
  },
  {
    exercise: 'updateOrder',
    mistake: 'move only',
    source: order('  return moveBall(ball, dt);'),
    hint: /never calls handleBoundaryCollision/,
  },
  {
    exercise: 'updateOrder',
    mistake: 'check only',
    source: order('  return handleBoundaryCollision(ball, bounds);'),
    hint: /never calls moveBall/,
  },
  {
    exercise: 'updateOrder',
    mistake: 'move twice',
    source: order(
      '  ball = moveBall(ball, dt);\n  ball = moveBall(ball, dt);\n  return handleBoundaryCollision(ball, bounds);',
    ),
    hint: /moveBall is called 2 times/,
  },
  {
    exercise: 'updateOrder',
    mistake: 'results thrown away',
    source: order(
      '  moveBall(ball, dt);\n  handleBoundaryCollision(ball, bounds);\n  return ball;',
    ),
    hint: /returns the ball it was given/,
  },
  {
    exercise: 'updateOrder',
    mistake: 'moves by a whole second',
    source: order('  return handleBoundaryCollision(moveBall(ball, 1), bounds);'),
    hint: /moveBall was given dt = 1/,
  },
  // wallVec (Part 3, Q4b)
  {
    exercise: 'wallVector',
    mistake: 'a − b',
    source: wall('return { x: a.x - b.x, y: a.y - b.y };'),
    hint: /Sign: your vector/,
  },
  {
    exercise: 'wallVector',
    mistake: 'x and y swapped',
    source: wall('return { x: b.y - a.y, y: b.x - a.x };'),
    hint: /x and y swapped/,
  },
  {
    exercise: 'wallVector',
    mistake: 'a + b',
    source: wall('return { x: a.x + b.x, y: a.y + b.y };'),
    hint: /You added the ends/,
  },
  {
    exercise: 'wallVector',
    mistake: 'the top point',
    source: wall('return { x: b.x, y: b.y };'),
    hint: /the top point b/,
  },
  {
    exercise: 'wallVector',
    mistake: 'the centre',
    source: wall('return { x: (a.x + b.x) / 2, y: (a.y + b.y) / 2 };'),
    hint: /the wall's centre/,
  },
  {
    exercise: 'wallVector',
    mistake: 'normalised',
    source: wall('return new Vector2(b.x - a.x, b.y - a.y).normalized;'),
    hint: /Normalised: wallVec keeps the wall's length/,
  },
  {
    exercise: 'wallVector',
    mistake: 'half of it',
    source: wall('return { x: (b.x - a.x) / 2, y: (b.y - a.y) / 2 };'),
    hint: /Half of wallVec/,
  },
  {
    exercise: 'wallVector',
    mistake: 'a typo in y (b.y − a.x)',
    source: wall('return { x: b.x - a.x, y: b.y - a.x };'),
    hint: /x is right, y is not/,
  },
  // normalVec (Part 3, Q4b)
  {
    exercise: 'normalVector',
    mistake: 'not normalised',
    source: normal('return { x: -w.y, y: w.x };'),
    hint: /Not normalised/,
  },
  {
    exercise: 'normalVector',
    mistake: 'the other normal (y, −x)',
    source: normal('return { x: w.y / len, y: -w.x / len };'),
    hint: /other normal.*Perpendicular turns it counter-clockwise, \(−y, x\)/,
  },
  {
    exercise: 'normalVector',
    mistake: 'along the wall',
    source: normal('return { x: w.x / len, y: w.y / len };'),
    hint: /runs along the wall/,
  },
  {
    exercise: 'normalVector',
    mistake: '(y, x): swapped without the minus',
    source: normal('return { x: w.y / len, y: w.x / len };'),
    hint: /no minus sign/,
  },
  {
    exercise: 'normalVector',
    mistake: 'divided by |wallVec|²',
    source: normal('return { x: -w.y / (len * len), y: w.x / (len * len) };'),
    hint: /Divided by \|wallVec\|²/,
  },
  {
    exercise: 'normalVector',
    mistake: 'the perpendicular of the top point',
    source: normal('return Vector2.Perpendicular(wall.b).normalized;'),
    hint: /perpendicular of the top point b/,
  },
  {
    exercise: 'normalVector',
    mistake: 'divides by zero on a zero-length wall',
    source: normal('return { x: -w.y / len, y: w.x / len };'),
    hint: /zero length.*NaN/,
  },
  // IsCollidingWith (Part 3, Q4c)
  {
    exercise: 'isColliding',
    mistake: '`<` for `<=`',
    source: colliding(LINE_D, 'd < ball.radius'),
    hint: /`<` for `<=`/,
  },
  {
    exercise: 'isColliding',
    mistake: 'd² compared with r',
    source: colliding(LINE_D, 'd * d <= ball.radius'),
    hint: /comparing d² with r/,
  },
  {
    exercise: 'isColliding',
    mistake: 'no absolute value',
    source: colliding('Vector2.Dot(p.minus(c), n)'),
    hint: /absolute value/,
  },
  {
    exercise: 'isColliding',
    mistake: 'the radius left out',
    source: colliding(LINE_D, 'd <= 0'),
    hint: /radius left out/,
  },
  {
    exercise: 'isColliding',
    mistake: 'the diameter',
    source: colliding(LINE_D, 'd <= 2 * ball.radius'),
    hint: /diameter/,
  },
  {
    exercise: 'isColliding',
    mistake: 'measured to the centre',
    source: colliding('Vector2.Distance(p, c)'),
    hint: /measuring to the wall’s centre point/,
  },
  {
    exercise: 'isColliding',
    mistake: 'measured to the ends',
    source: colliding('Math.min(Vector2.Distance(p, wall.a), Vector2.Distance(p, wall.b))'),
    hint: /measuring to the wall’s ends a and b/,
  },
  {
    exercise: 'isColliding',
    mistake: 'measured along the wall',
    source: colliding('Math.abs(Vector2.Dot(p.minus(c), w.normalized))'),
    hint: /measuring along the wall/,
  },
  {
    exercise: 'isColliding',
    mistake: 'an un-normalised normal',
    source: colliding('Math.abs(Vector2.Dot(p.minus(c), Vector2.Perpendicular(w)))'),
    hint: /un-normalised normal/,
  },
  // The response (Part 4, Q5)
  {
    exercise: 'response',
    mistake: 'vf = vi',
    source: response('return vi;'),
    hint: /vf = vi: the velocity did not change/,
  },
  {
    exercise: 'response',
    mistake: 'vi − 2P',
    source: response('return Vector2.from(vi).minus(P.times(2));'),
    hint: /Sign: vf = vi − 2P/,
  },
  {
    exercise: 'response',
    mistake: 'P added once',
    source: response('return P.plus(vi);'),
    hint: /P was added once/,
  },
  {
    exercise: 'response',
    mistake: 'P subtracted once',
    source: response('return Vector2.from(vi).minus(P);'),
    hint: /P was subtracted once/,
  },
  {
    exercise: 'response',
    mistake: '2P only',
    source: response('return P.times(2);'),
    hint: /2P = .* only/,
  },
  {
    exercise: 'response',
    mistake: 'vf = −vi',
    source: response('return Vector2.from(vi).negated();'),
    hint: /only works head-on/,
  },
  {
    exercise: 'response',
    mistake: 'n not normalised',
    source: response(
      'const perp = Vector2.Perpendicular(w);\n  return perp.times(-2 * Vector2.Dot(vi, perp)).plus(vi);',
    ),
    hint: /Not normalised: P = /,
  },
  {
    exercise: 'response',
    mistake: 'reflected across wallVec',
    source: response(
      'const m = w.normalized;\n  return Vector2.Project(Vector2.from(vi).negated(), m).times(2).plus(vi);',
    ),
    hint: /reflected across the wall’s own direction/,
  },
  {
    exercise: 'response',
    mistake: 'divides by zero on a zero-length wall',
    source: `function collisionResponse(vi, wall) {
  const w = { x: wall.b.x - wall.a.x, y: wall.b.y - wall.a.y };
  const len = Math.hypot(w.x, w.y);
  const n = { x: -w.y / len, y: w.x / len };
  const k = -2 * (vi.x * n.x + vi.y * n.y);
  return { x: vi.x + k * n.x, y: vi.y + k * n.y };
}`,
    hint: /zero length.*NaN/,
  },
];
