/**
 * URL parameter validation. A `ParamReader` reads typed values from a query string and never
 * throws: a bad value is ignored, the default is used, and a human-readable problem is recorded
 * so the page can show "ignored bad parameter … using …".
 *
 *   const params = new ParamReader(location.search);
 *   const speed = params.number('speed', 300, { min: 1, max: 5000 });
 *   const mode = params.oneOf('mode', ['ai', '2p'] as const, 'ai');
 *   params.reportUnknown();          // "unknown parameter 'foo' ignored"
 *   if (params.problems.length) showNotice(params.problems.join(' '));
 */

export type NumberRule = Readonly<{
  min?: number;
  max?: number;
  /** Require a whole number. */
  integer?: boolean;
}>;

import type { Vec2 } from '../physics';

/** Longest parameter name or value quoted in a notice (a 100 KB name must not make a 100 KB notice). */
const SHOWN = 40;

/** `text` cut to `max` characters with an ellipsis. */
export function shorten(text: string, max = SHOWN): string {
  return text.length > max ? `${text.slice(0, max)}…` : text;
}

function formatNumber(n: number): string {
  return Number.isInteger(n) ? String(n) : String(Number(n.toPrecision(6)));
}

function describeRule(rule: NumberRule): string {
  const kind = rule.integer ? 'a whole number' : 'a number';
  const { min, max } = rule;
  if (min !== undefined && max !== undefined) {
    return `${kind} from ${formatNumber(min)} to ${formatNumber(max)}`;
  }
  if (min !== undefined) return `${kind} ≥ ${formatNumber(min)}`;
  if (max !== undefined) return `${kind} ≤ ${formatNumber(max)}`;
  return kind;
}

function showValue(v: unknown): string {
  if (typeof v === 'object' && v !== null) {
    if ('x' in v && 'y' in v) return `${(v as Vec2).x},${(v as Vec2).y}`;
    if (Array.isArray(v)) return v.join(',');
  }
  return String(v);
}

/**
 * Whether decimal text (already matched by DECIMAL) names exactly the integer `n`: its digits
 * shifted by the exponent leave no non-zero fraction, and the integer they spell is `n` to the
 * digit (BigInt), so "2.0000000000000001" (a double's 2) and "9007199254740993" (2^53 + 1, read
 * as 2^53) are not exact whole numbers.
 */
function isExactInteger(t: string, n: number): boolean {
  const m = DECIMAL.exec(t);
  if (!m) return false;
  const intDigits = m[2] ?? '';
  const all = intDigits + (m[3] ?? '') + (m[4] ?? '');
  const lead = /^0*/.exec(all)![0].length;
  const digits = all.slice(lead).replace(/0+$/, ''); // significant digits only
  if (digits === '') return n === 0;
  // Where the decimal point falls in `digits` (n is finite, so this stays within a few hundred).
  const point = intDigits.length - lead + Number(m[5] ?? '0');
  if (point < digits.length) return false; // a non-zero digit after the point
  const sign = m[1] === '-' ? -1n : 1n;
  return sign * BigInt(digits + '0'.repeat(point - digits.length)) === BigInt(n);
}

/** Plain decimal notation: sign, integer digits, fraction digits, exponent. */
const DECIMAL = /^([+-]?)(?:(\d+)\.?(\d*)|\.(\d+))(?:e([+-]?\d+))?$/i;

/**
 * Parses one finite number with the rule, or returns a reason it is not acceptable. Text whose
 * number a double cannot hold is refused with that reason, never rounded quietly: a value too
 * large (1e999 → Infinity), one too close to 0 (1e-400 → 0: a seed of 1e-400 must not silently
 * become 0), and, for a whole-number rule, text that is not exactly a whole number a
 * double holds (2.0000000000000001, 9007199254740993).
 */
export function parseNumber(text: string, rule: NumberRule = {}): number | { error: string } {
  const t = text.trim();
  const expected = `expected ${describeRule(rule)}`;
  // Number('') is 0 and Number('0x10') is 16: accept plain decimal notation only.
  const m = DECIMAL.exec(t);
  if (!m) return { error: expected };
  const n = Number(t);
  if (!Number.isFinite(n))
    return { error: `too large: a number this big is stored as Infinity; ${expected}` };
  const nonZeroDigits = /[1-9]/.test((m[2] ?? '') + (m[3] ?? '') + (m[4] ?? ''));
  if (n === 0 && nonZeroDigits) {
    return { error: `too close to 0: it would be stored as 0; ${expected}` };
  }
  if (rule.integer && !isExactInteger(t, n)) {
    return Number.isInteger(n)
      ? {
          error: `not exactly a whole number a double can hold: it would be stored as ${n}; ${expected}`,
        }
      : { error: expected };
  }
  if ((rule.min !== undefined && n < rule.min) || (rule.max !== undefined && n > rule.max)) {
    return { error: `expected ${describeRule(rule)}` };
  }
  return n;
}

export class ParamReader {
  /** Human-readable problems found so far, one sentence each. */
  readonly problems: string[] = [];
  private readonly params: URLSearchParams;
  private readonly read = new Set<string>();

  constructor(search: string | URLSearchParams) {
    this.params = typeof search === 'string' ? new URLSearchParams(search) : search;
  }

  /** True when the parameter is present (even if empty). */
  has(name: string): boolean {
    this.read.add(name);
    return this.params.has(name);
  }

  /** The raw text, or undefined when absent. Repeated parameters: the last one wins. */
  raw(name: string): string | undefined {
    this.read.add(name);
    const all = this.params.getAll(name);
    return all.length ? all[all.length - 1] : undefined;
  }

  /** A finite number within the rule's range, or `fallback`. */
  number(name: string, fallback: number, rule: NumberRule = {}): number {
    const text = this.raw(name);
    if (text === undefined) return fallback;
    const n = parseNumber(text, rule);
    if (typeof n === 'number') return n;
    return this.reject(name, text, n.error, fallback);
  }

  /** One of `options` (exact, case-sensitive), or `fallback`. */
  oneOf<const T extends string>(name: string, options: readonly T[], fallback: T): T {
    const text = this.raw(name);
    if (text === undefined) return fallback;
    if ((options as readonly string[]).includes(text)) return text as T;
    return this.reject(name, text, `expected one of ${options.join(', ')}`, fallback);
  }

  /** 1/true/yes/on or 0/false/no/off; a bare `?name` means true. */
  boolean(name: string, fallback: boolean): boolean {
    const text = this.raw(name);
    if (text === undefined) return fallback;
    const t = text.trim().toLowerCase();
    if (t === '' || t === '1' || t === 'true' || t === 'yes' || t === 'on') return true;
    if (t === '0' || t === 'false' || t === 'no' || t === 'off') return false;
    return this.reject(name, text, 'expected true or false', fallback);
  }

  /** A vector written "x,y", each part a finite number within the rule, or `fallback`. */
  vector(name: string, fallback: Vec2, rule: NumberRule = {}): Vec2 {
    const text = this.raw(name);
    if (text === undefined) return fallback;
    const parts = text.split(',');
    const why = `expected "x,y" with each ${describeRule(rule)}`;
    if (parts.length !== 2) return this.reject(name, text, why, fallback);
    const x = parseNumber(parts[0] ?? '', rule);
    const y = parseNumber(parts[1] ?? '', rule);
    if (typeof x !== 'number' || typeof y !== 'number')
      return this.reject(name, text, why, fallback);
    return { x, y };
  }

  /**
   * A comma-separated list, each item parsed by `item` (return undefined to reject it); the
   * whole list falls back when any item is bad or the count is outside [minItems, maxItems].
   */
  list<T>(
    name: string,
    item: (text: string) => T | undefined,
    fallback: readonly T[],
    options: Readonly<{ minItems?: number; maxItems?: number; describe?: string }> = {},
  ): readonly T[] {
    const text = this.raw(name);
    if (text === undefined) return fallback;
    const what = options.describe ?? 'a comma-separated list';
    const parts = text === '' ? [] : text.split(',');
    const min = options.minItems ?? 0;
    const max = options.maxItems ?? Infinity;
    if (parts.length < min || parts.length > max) {
      const count = max === Infinity ? `at least ${min}` : `${min} to ${max}`;
      return this.reject(name, text, `expected ${what} of ${count} items`, fallback);
    }
    const out: T[] = [];
    for (const p of parts) {
      const v = item(p.trim());
      if (v === undefined)
        return this.reject(name, text, `expected ${what}; bad item "${p}"`, fallback);
      out.push(v);
    }
    return out;
  }

  /**
   * Records one problem naming the parameters present that no reader method asked for: up to
   * three names (each shortened), then "and N more" (500 unknown parameters make one notice,
   * not 500).
   */
  reportUnknown(): void {
    const unknown = [...new Set(this.params.keys())].filter((name) => !this.read.has(name));
    if (unknown.length === 0) return;
    const shown = unknown.slice(0, 3).map((n) => JSON.stringify(shorten(n, 24)));
    const more = unknown.length - shown.length;
    const list = more > 0 ? `${shown.join(', ')} and ${more} more` : shown.join(' and ');
    this.problems.push(`Ignored unknown parameter${unknown.length > 1 ? 's' : ''} ${list}.`);
  }

  /**
   * All problems as one notice text (or null when there are none): the first three, then how
   * many more, so a broken link gives one short notice.
   */
  summary(): string | null {
    if (this.problems.length === 0) return null;
    const first = this.problems.slice(0, 3).join(' ');
    const more = this.problems.length - 3;
    return more > 0 ? `${first} (and ${more} more problems with this address)` : first;
  }

  /** Records a custom problem (for cross-field checks) and returns `fallback`. */
  reject<T>(name: string, text: string, why: string, fallback: T): T {
    this.problems.push(
      `Ignored bad parameter ${shorten(name, 24)}=${JSON.stringify(shorten(text))} (${why}); using ${shorten(showValue(fallback))}.`,
    );
    return fallback;
  }
}
