/**
 * The layer rules (.dependency-cruiser.cjs, run by `npm run lint`) checked through
 * dependency-cruiser's own API: a fixture tree with one deliberately wrong import of each kind
 * must be refused rule by rule, an allowed import must pass, and the real src/ and scripts/ must
 * be clean.
 */
import { createRequire } from 'node:module';
import { join, resolve } from 'node:path';
import { cruise, type ICruiseResult, type IViolation } from 'dependency-cruiser';
import { describe, expect, it } from 'vitest';

const root = resolve(import.meta.dirname, '..', '..');
const fixture = join(root, 'tests', 'architecture', 'fixtures', 'wrong');
const config = createRequire(import.meta.url)(join(root, '.dependency-cruiser.cjs')) as {
  forbidden: { name: string; severity: string }[];
  options: Record<string, unknown>;
};

async function violationsIn(baseDir: string, dirs: string[]): Promise<IViolation[]> {
  const { output } = await cruise(
    dirs,
    {
      ...config.options,
      // The fixture lives under tests/, which the real run excludes; cruise it from its own root.
      exclude: { path: '^(dist|bench-results)/' },
      baseDir,
      validate: true,
      ruleSet: { forbidden: config.forbidden } as never,
      outputType: 'json',
    },
    undefined,
    { tsConfig: { fileName: join(root, 'tsconfig.node.json') } },
  );
  const result = (typeof output === 'string' ? JSON.parse(output) : output) as ICruiseResult;
  return result.summary.violations;
}

/** "rule: from -> to" for each violation, sorted, with node_modules paths shortened. */
function lines(violations: IViolation[]): string[] {
  return violations
    .map(
      (v) => `${v.rule.name}: ${v.from} -> ${v.to.replace(/^.*node_modules\/([^/]+)\/.*$/, '$1')}`,
    )
    .sort();
}

describe('layer rules (dependency-cruiser)', () => {
  it('refuses each deliberately wrong import in the fixture, and only those', async () => {
    const found = lines(await violationsIn(fixture, ['src']));
    expect(found).toEqual(
      [
        'physics-is-a-leaf: src/physics/reachesUp.ts -> src/render/draw.ts',
        'no-circular: src/sim/cycleA.ts -> src/sim/cycleB.ts',
        'no-node-in-src: src/sim/readsFiles.ts -> fs',
        'portable-no-browser-packages: src/lab/usesHowler.ts -> howler',
        'lab-beside: src/lab/usesAudio.ts -> src/audio/beep.ts',
        'pages-on-top: src/app/shell.ts -> src/app/pages/entry.ts',
        'no-circular: src/app/pages/entry.ts -> src/app/shell.ts',
      ].sort(),
    );
    // audio/beep.ts -> sim/cycleA.ts is allowed (audio may import sim): not in the list above.
  }, 60_000);

  it('every rule is an error, so lint fails on it', () => {
    expect(config.forbidden.length).toBeGreaterThanOrEqual(10);
    for (const rule of config.forbidden) expect(rule.severity, rule.name).toBe('error');
  });

  it('the real tree breaks no rule', async () => {
    expect(lines(await violationsIn(root, ['src', 'scripts']))).toEqual([]);
  }, 120_000);
});
