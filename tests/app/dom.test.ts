import { describe, expect, it } from 'vitest';
import { byId, el } from '../../src/app/dom';

/** Just enough of a Document for dom.ts, with an innerHTML that must never be touched. */
class FakeNode {
  children: (FakeNode | string)[] = [];
  attrs: Record<string, string> = {};
  className = '';
  textContent: string | null = '';
  constructor(readonly tagName: string) {}
  setAttribute(k: string, v: string) {
    this.attrs[k] = v;
  }
  append(...nodes: (FakeNode | string)[]) {
    this.children.push(...nodes);
  }
  set innerHTML(_v: string) {
    throw new Error('innerHTML must not be used');
  }
}
function fakeDoc(ids: Record<string, FakeNode> = {}) {
  return {
    getElementById: (id: string) => ids[id] ?? null,
    createElement: (tag: string) => new FakeNode(tag.toUpperCase()),
  } as unknown as Document;
}

describe('byId', () => {
  it('returns the element with that id', () => {
    const canvas = new FakeNode('CANVAS');
    expect(byId('canvas', fakeDoc({ canvas }))).toBe(canvas);
  });
  it('throws an Error naming the missing id', () => {
    expect(() => byId('win-title', fakeDoc())).toThrow(/#win-title/);
  });
});

describe('el', () => {
  it('sets class, attributes and text as text (markup stays literal)', () => {
    const li = el(
      'li',
      { className: 'on', text: '<b>x</b>', attrs: { 'data-k': 'v' } },
      [],
      fakeDoc(),
    ) as unknown as FakeNode;
    expect(li.tagName).toBe('LI');
    expect(li.className).toBe('on');
    expect(li.attrs).toEqual({ 'data-k': 'v' });
    expect(li.textContent).toBe('<b>x</b>');
  });
  it('appends children in order, strings as text', () => {
    const doc = fakeDoc();
    const dt = el('dt', { text: 'v' }, [], doc);
    const dl = el('dl', {}, [dt, 'and <i>'], doc) as unknown as FakeNode;
    expect(dl.children).toEqual([dt, 'and <i>']);
    expect(dl.className).toBe('');
  });
});
