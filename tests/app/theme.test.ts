/**
 * The shared theme's colours are readable: each text colour on each surface it is drawn on has a
 * WCAG 2 contrast of at least 4.5:1 (issue 10 item 15: the red was 4.34:1 on panels). The
 * colours are read from src/app/theme.css itself, and the contrast is computed from the WCAG
 * definition (relative luminance of linearised sRGB), not taken from the file's comments.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';

const css = readFileSync(join(import.meta.dirname, '..', '..', 'src', 'app', 'theme.css'), 'utf8');
const root = css.slice(css.indexOf(':root {'), css.indexOf('}', css.indexOf(':root {')));

function token(name: string): string {
  const match = new RegExp(`--${name}:\\s*(#[0-9a-fA-F]{6})`).exec(root);
  if (!match?.[1]) throw new Error(`--${name} is not a #rrggbb colour in theme.css`);
  return match[1];
}

/** WCAG 2 relative luminance of #rrggbb. */
function luminance(hex: string): number {
  const channel = (i: number): number => {
    const c = parseInt(hex.slice(1 + 2 * i, 3 + 2 * i), 16) / 255;
    return c <= 0.03928 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
  };
  return 0.2126 * channel(0) + 0.7152 * channel(1) + 0.0722 * channel(2);
}

function contrast(a: string, b: string): number {
  const [hi, lo] = [luminance(a), luminance(b)].sort((x, y) => y - x) as [number, number];
  return (hi + 0.05) / (lo + 0.05);
}

describe('theme.css contrast', () => {
  it('computes the WCAG ratio correctly (black on white is 21:1, a colour on itself 1:1)', () => {
    expect(contrast('#000000', '#ffffff')).toBeCloseTo(21, 10);
    expect(contrast('#17233a', '#17233a')).toBe(1);
    // The old red on the panel: the 4.34:1 the issue measured.
    expect(contrast('#ef476f', '#17233a')).toBeCloseTo(4.34, 2);
  });

  const texts = ['text', 'muted', 'accent', 'secondary', 'danger', 'ok'];
  const surfaces = ['bg', 'panel', 'panel-2', 'error-bg'];
  for (const text of texts)
    for (const surface of surfaces)
      it(`--${text} on --${surface} is at least 4.5:1`, () => {
        expect(contrast(token(text), token(surface))).toBeGreaterThanOrEqual(4.5);
      });

  it('dark text on the filled buttons (primary, pressed, update) is at least 4.5:1', () => {
    expect(contrast(token('bg'), token('accent'))).toBeGreaterThanOrEqual(4.5);
    expect(contrast(token('bg'), token('secondary'))).toBeGreaterThanOrEqual(4.5);
  });

  it('has a projector mode with larger type than the default, on every screen width', () => {
    // The root size each rule sets, read rule by rule (comments dropped, @media blocks kept
    // apart): a commented-out or later-overridden value cannot pass.
    for (const media of ['', '(max-width: 700px)']) {
      const base = px(declared('html', 'font-size', media));
      const projector = px(declared('html.projector', 'font-size', media));
      expect(projector, `html.projector font-size ${media || 'by default'}`).toBeGreaterThan(base);
    }
    // Bigger hit areas for every kind of control, so the back row can aim at them.
    for (const control of ['button', '.button', 'select', 'input']) {
      expect(px(declared(`html.projector ${control}`, 'min-height'))).toBeGreaterThanOrEqual(56);
    }
  });
});

type Rule = { media: string; selectors: string[]; decls: Map<string, string> };

/** theme.css as rules: each with its selectors, declarations and enclosing @media ('' if none). */
function rules(text: string): Rule[] {
  const out: Rule[] = [];
  const body = text.replace(/\/\*[\s\S]*?\*\//g, '');
  const parse = (chunk: string, media: string): void => {
    let i = 0;
    while (i < chunk.length) {
      const open = chunk.indexOf('{', i);
      if (open < 0) return;
      const head = chunk.slice(i, open).trim();
      let depth = 1;
      let j = open + 1;
      for (; j < chunk.length && depth > 0; j++) {
        if (chunk[j] === '{') depth++;
        else if (chunk[j] === '}') depth--;
      }
      const inner = chunk.slice(open + 1, j - 1);
      if (head.startsWith('@media')) parse(inner, head.slice('@media'.length).trim());
      else if (!head.startsWith('@')) {
        const decls = new Map<string, string>();
        for (const d of inner.split(';')) {
          const colon = d.indexOf(':');
          if (colon > 0) decls.set(d.slice(0, colon).trim(), d.slice(colon + 1).trim());
        }
        out.push({ media, selectors: head.split(',').map((x) => x.trim()), decls });
      }
      i = j;
    }
  };
  parse(body, '');
  return out;
}

/** The value the last rule for `selector` (in `media`, or outside any @media) gives `property`. */
function declared(selector: string, property: string, media = ''): string {
  const hits = rules(css).filter(
    (r) => r.media === media && r.selectors.includes(selector) && r.decls.has(property),
  );
  const value = hits.at(-1)?.decls.get(property);
  if (value === undefined)
    throw new Error(`theme.css sets no ${property} for ${selector} ${media}`);
  return value;
}

function px(value: string): number {
  const m = /^(\d+(?:\.\d+)?)px$/.exec(value);
  if (!m) throw new Error(`${value} is not a px length`);
  return Number(m[1]);
}
