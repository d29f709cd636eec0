/** The worksheet's SimpleCollision scene as pure rules: spec, state, actions, step, overlay. No DOM. */
export * from './spec';
export * from './state';
export * from './actions';
export * from './bounce';
export * from './hooks';
export * from './step';
export * from './overlay';
export * from './cue';
export * from './model';
export * from './predict';
export * from './typed';
