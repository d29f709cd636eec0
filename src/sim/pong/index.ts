/** Pong's pure rules: state, step, AI and the scene's model. No DOM. */
export * from './config';
export * from './state';
export * from './rules';
export * from './ball';
export * from './student';
export * from './ai';
export * from './match';
export * from './players';
export * from './model';
export * from '../random';

/** The fixed step the page runs Pong at (seconds). */
export const PONG_DT = 1 / 120;
export * from './bugDemos';
export * from './engineDemos';
export * from './compare';
