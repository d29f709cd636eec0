import { describe, expect, it } from 'vitest';
import { consoleText } from '../../../src/app/student/console';

describe('the Console', () => {
  it('shows a run of the same line once, counted, as Unity’s Collapse', () => {
    expect(consoleText(['a', 'a', 'a', 'b', 'a'])).toBe('a  ×3\nb\na');
  });
  it('keeps lines that differ, in order, and an empty console empty', () => {
    expect(consoleText(['x = 1', 'x = 2'])).toBe('x = 1\nx = 2');
    expect(consoleText([])).toBe('');
  });
});
