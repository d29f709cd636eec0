/** The pool page's two scenes in fixed words: the canvas's label, the help line, the note. */
import type { SceneText } from './controller';

export const WORKSHEET_TEXT: SceneText = {
  ariaLabel:
    'Worksheet scene: a ball and an angled wall. Drag the ball or the wall ends; press elsewhere and pull back to shoot.',
  help: [
    'Drag the ball or a wall end (',
    { b: 'a' },
    ' bottom, ',
    { b: 'b' },
    ' top). Press elsewhere and pull away from the ball to aim; release to shoot; ',
    { kbd: 'Esc' },
    ' or a second button cancels. ',
    { kbd: 'Space' },
    ' pause, ',
    { kbd: '.' },
    ' step.',
  ],
  sideNote:
    'IsCollidingWith tests the distance to the wall segment (its nearest point, kept between ' +
    'a and b), as the physics does. |n·(p − centre)| is the distance to the wall’s infinite ' +
    'line (n·(p − centre) is negative on the far side): beside the wall they agree; past an ' +
    'end it stays small while the ball misses.',
};

export const TABLE_TEXT: SceneText = {
  ariaLabel:
    'Pool table. Drag a ball to move it; press elsewhere and pull back from the cue ball to shoot.',
  help: [
    'Press on the cloth and pull away from the cue ball to aim (the ghost ball shows the first contact); release to shoot; ',
    { kbd: 'Esc' },
    ' or a second button cancels. Drag any ball to move it. Not modelled: spin, throw, jumps — see Model.',
  ],
  sideNote: null,
};
