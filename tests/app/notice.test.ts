/**
 * Notices are cut to a readable length without losing their conclusion. Regression: the cut
 * kept only the first 400 characters, so the pool page's notice for a broken link lost its last
 * sentence, "Showing the default worksheet scene", the one that says what the page did.
 */
import { describe, expect, it } from 'vitest';
import { MAX_NOTICE_CHARS, NEWS_MS, noticeLifetime, shortenNotice } from '../../src/app/notice';

describe('shortenNotice', () => {
  it('leaves a notice within the limit as it is', () => {
    const text = 'Ignored bad parameter r="-1"; using 0.5.';
    expect(shortenNotice(text)).toBe(text);
    const exact = 'x'.repeat(MAX_NOTICE_CHARS);
    expect(shortenNotice(exact)).toBe(exact);
  });

  it('keeps the beginning and the final sentence of a long notice, and cuts the middle', () => {
    const head = 'Ignored bad parameter ball="NaN,0". ';
    const middle = 'Ignored bad parameter junk="…". '.repeat(200);
    const last = 'Showing the default worksheet scene.';
    const out = shortenNotice(head + middle + last);
    expect(out.length).toBeLessThanOrEqual(MAX_NOTICE_CHARS + 3);
    expect(out.startsWith(head)).toBe(true);
    expect(out.endsWith(last)).toBe(true);
    expect(out).toContain(' … ');
  });

  it('bounds a 100 KB parameter name', () => {
    expect(shortenNotice('a'.repeat(100_000)).length).toBeLessThanOrEqual(MAX_NOTICE_CHARS + 3);
  });
});

describe('noticeLifetime', () => {
  it('closes news by itself and keeps a warning or an error until it is dismissed', () => {
    expect(noticeLifetime('info')).toBe(NEWS_MS);
    expect(noticeLifetime('warning')).toBeNull();
    expect(noticeLifetime('error')).toBeNull();
  });

  it('takes a given time over the default, and Infinity (or nonsense) as "until dismissed"', () => {
    expect(noticeLifetime('info', 2500)).toBe(2500);
    expect(noticeLifetime('warning', 2500)).toBe(2500);
    expect(noticeLifetime('info', Infinity)).toBeNull();
    expect(noticeLifetime('info', Number.NaN)).toBeNull();
    expect(noticeLifetime('info', -1)).toBeNull();
  });
});
