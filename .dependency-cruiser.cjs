/**
 * Ricochet's layers, enforced by dependency-cruiser in `npm run lint` (see docs/architecture.md):
 *
 *   physics  <-  sim  <-  render, audio  <-  app  <-  app/pages (entries, on top)
 *     ^           ^
 *     +-----------+---- lab, student (beside: physics and sim only; run in Node and workers)
 *
 * Every rule is an error. Types-only imports count (tsPreCompilationDeps), so a layer cannot lean
 * on another's types either. DOM and Node *types* are kept out of the portable layers by
 * tsconfig.core.json (no DOM lib, no @types/node), checked in `npm run typecheck`; here the
 * matching imports are refused: Node built-ins anywhere under src/, and browser-only packages in
 * the portable layers.
 *
 * tests/architecture/layers.test.ts runs these rules on a deliberately wrong fixture
 * (tests/architecture/fixtures/wrong) and on the real tree.
 */

/** Layers that must run the same in the page, in a worker and in Node. */
const PORTABLE = '^src/(physics|sim|lab|student)/';
/** npm packages that need a page (window, document, Web Audio) — never in a portable layer. */
const BROWSER_ONLY_PACKAGES =
  '(^|/)node_modules/(howler|lil-gui|chart\\.js|codemirror|@codemirror/[^/]+|workbox-window)/|^virtual:pwa-';

/** Folders a layer may not import from; every src/ layer is listed. */
const forbidden = [
  {
    name: 'physics-is-a-leaf',
    comment: 'src/physics is pure maths: it imports nothing else of ours.',
    from: { path: '^src/physics/' },
    to: { path: '^src/(?!physics/)' },
  },
  {
    name: 'sim-imports-physics-only',
    comment: 'Scene rules (src/sim) may import src/physics and nothing above it.',
    from: { path: '^src/sim/' },
    to: { path: '^src/(render|audio|app|lab|student)/' },
  },
  {
    name: 'render-audio-import-sim-physics',
    comment: 'src/render and src/audio import src/sim and src/physics only (not each other).',
    from: { path: '^src/render/' },
    to: { path: '^src/(audio|app|lab|student)/' },
  },
  {
    name: 'audio-imports-sim-physics',
    comment: 'src/render and src/audio import src/sim and src/physics only (not each other).',
    from: { path: '^src/audio/' },
    to: { path: '^src/(render|app|lab|student)/' },
  },
  {
    name: 'lab-beside',
    comment: 'src/lab runs in Node and in workers: physics and sim only (never render/audio/app).',
    from: { path: '^src/lab/' },
    to: { path: '^src/(render|audio|app|student)/' },
  },
  {
    name: 'student-beside',
    comment:
      "src/student (the exercises' checks and runner logic): physics, sim and lab (the 'your code' lab method).",
    from: { path: '^src/student/' },
    to: { path: '^src/(render|audio|app)/' },
  },
  {
    name: 'pages-on-top',
    comment: 'Page entries (src/app/pages) are wiring on top: nothing imports them.',
    from: { path: '^src/', pathNot: '^src/app/pages/' },
    to: { path: '^src/app/pages/' },
  },
  {
    name: 'src-not-tests-or-scripts',
    comment: 'The site never imports test or script code.',
    from: { path: '^src/' },
    to: { path: '^(tests|scripts)/' },
  },
  {
    name: 'no-node-in-src',
    comment: 'Node built-ins (fs, path, ...) only in tests/ and scripts/.',
    from: { path: '^src/' },
    to: { dependencyTypes: ['core'] },
  },
  {
    name: 'portable-no-browser-packages',
    comment: 'physics, sim, lab and student run in Node too: no browser-only packages.',
    from: { path: PORTABLE },
    to: { path: BROWSER_ONLY_PACKAGES },
  },
  {
    name: 'no-circular',
    comment: 'No import cycles, types-only ones included.',
    from: {},
    to: { circular: true },
  },
  {
    name: 'not-to-unresolvable',
    comment:
      "An import that resolves to nothing is a typo or a missing package. (A package's wasm asked for as `?url` through its exports map cannot be resolved here; Vite resolves it, and the build fails if it cannot.)",
    from: {},
    to: { couldNotResolve: true, pathNot: '^virtual:|\\.wasm\\?url$' },
  },
].map((rule) => ({ severity: 'error', ...rule }));

/** @type {import('dependency-cruiser').IConfiguration} */
module.exports = {
  forbidden,
  options: {
    doNotFollow: { path: 'node_modules' },
    exclude: { path: '^(dist|bench-results)/|^tests/architecture/fixtures/' },
    tsPreCompilationDeps: true,
    tsConfig: { fileName: 'tsconfig.node.json' },
    enhancedResolveOptions: {
      exportsFields: ['exports'],
      conditionNames: ['import', 'require', 'node', 'default', 'types'],
      mainFields: ['module', 'main', 'types', 'typings'],
      extensions: ['.ts', '.mts', '.js', '.mjs', '.cjs', '.json', '.d.ts'],
    },
    reporterOptions: {
      dot: { collapsePattern: '^src/[^/]+(/pages)?|node_modules/(@[^/]+/)?[^/]+' },
      text: { highlightFocused: true },
    },
  },
};
