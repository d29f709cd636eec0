/** The findings page's Markdown is rendered at build time: headings get ids, tables scroll, paths stay in docs/. */
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { injectMarkdown, renderMarkdown, slug } from '../../scripts/vite-findings';

const root = resolve(import.meta.dirname, '..', '..');

describe('vite-findings', () => {
  it('renders headings with GitHub-style ids, shifted on request, and wraps tables', () => {
    const html = renderMarkdown('# The lab: speed\n\n| a | b |\n|---|---|\n| 1 | 2 |\n', 1);
    expect(html).toContain('<h2 id="the-lab-speed">The lab: speed</h2>');
    expect(html).toContain('<div class="table-scroll"><table>');
    expect(slug('Where `swept` fails')).toBe('where-swept-fails');
  });

  it('replaces a marker with the rendered file from docs/', () => {
    const out = injectMarkdown('<main><!-- markdown: docs/findings.md --></main>', root);
    expect(out).not.toContain('<!--');
    expect(out).toContain('<h2 id="what-we-found-in-plain-words">');
  });

  it('refuses a path outside docs/ or a file that is not Markdown', () => {
    expect(() => injectMarkdown('<!-- markdown: docs/../package.json -->', root)).toThrow(
      /under docs/,
    );
    expect(() => injectMarkdown('<!-- markdown: docs/bench-quick.json -->', root)).toThrow(
      /under docs/,
    );
  });

  it('fails the build, naming the file, when it is missing', () => {
    expect(() => injectMarkdown('<!-- markdown: docs/no-such.md -->', root)).toThrow(/no-such\.md/);
  });
});
