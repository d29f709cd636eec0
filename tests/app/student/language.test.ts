/**
 * A tab's language on the page: remembered per exercise, each language's code saved apart (so a
 * switch loses nothing), carried in Share links (an old link is JavaScript; a made-up language
 * reads as JavaScript), the file name and type, and the tabs "Download for Unity" exports.
 */
import { describe, expect, it } from 'vitest';
import type { KeyValueStore } from '../../../src/app/storage';
import {
  fileFor,
  languageKey,
  languageOfFile,
  loadLanguage,
  readLanguage,
  saveLanguage,
  starterFor,
} from '../../../src/app/student/language';
import { codeKey, loadCode, readShared, saveCode, shareHash } from '../../../src/app/student/store';
import { tabsForUnity } from '../../../src/app/student/unityDownload';
import { CSHARP_STARTERS } from '../../../src/student/csharp/starters';
import { STARTERS } from '../../../src/student/starters';
import { compressToEncodedURIComponent } from 'lz-string';

function memory(): KeyValueStore & { map: Map<string, string> } {
  const map = new Map<string, string>();
  return {
    map,
    getItem: (k) => map.get(k) ?? null,
    setItem: (k, v) => void map.set(k, v),
    removeItem: (k) => void map.delete(k),
  };
}

describe('the language of a tab', () => {
  it('is JavaScript until C# is chosen, and is remembered per exercise', () => {
    const s = memory();
    expect(loadLanguage(s, 'response')).toBe('javascript');
    saveLanguage(s, 'response', 'csharp');
    expect(loadLanguage(s, 'response')).toBe('csharp');
    expect(loadLanguage(s, 'wallVector')).toBe('javascript');
  });
  it('reads anything else saved as JavaScript, and leaves it as it is', () => {
    const s = memory();
    s.setItem(languageKey('response'), 'cobol');
    expect(loadLanguage(s, 'response')).toBe('javascript');
    expect(s.getItem(languageKey('response'))).toBe('cobol');
  });
  it('says when a saved language is not one (corrupt or hand-edited), and names it', () => {
    const s = memory();
    s.setItem(languageKey('response'), 'C#');
    const r = readLanguage(s, 'response');
    expect(r.language).toBe('javascript');
    expect(r.notice).toContain('"C#"');
    s.setItem(languageKey('response'), 'x'.repeat(5000));
    expect(readLanguage(s, 'response').notice!.length).toBeLessThan(300);
    for (const ok of [null, 'javascript', 'csharp']) {
      if (ok === null) s.removeItem(languageKey('wallVector'));
      else s.setItem(languageKey('wallVector'), ok);
      expect(readLanguage(s, 'wallVector').notice).toBeUndefined();
    }
  });
  it('a store that throws reads as JavaScript, silently (the page says storage is off)', () => {
    const s = {
      ...memory(),
      getItem: () => {
        throw new Error('denied');
      },
    };
    expect(readLanguage(s, 'response')).toEqual({ language: 'javascript' });
  });
  it('keeps each language’s code apart: saving C# leaves the JavaScript', () => {
    const s = memory();
    saveCode(s, 'response', 'function collisionResponse(vi) { return vi; }');
    saveCode(s, 'response', 'public class Table2D {}', 'csharp');
    expect(loadCode(s, 'response').source).toBe('function collisionResponse(vi) { return vi; }');
    expect(loadCode(s, 'response', 'csharp').source).toBe('public class Table2D {}');
    expect(codeKey('response')).toBe('ricochet:code:response');
    expect(codeKey('response', 'csharp')).toBe('ricochet:code:response:csharp');
  });
  it('unreadable C# code is kept aside under its own key', () => {
    const s = memory();
    s.setItem(codeKey('response', 'csharp'), 'not json');
    const l = loadCode(s, 'response', 'csharp');
    expect(l.unreadable).toBe('not json');
    expect(s.getItem('ricochet:code:response:csharp:unreadable')).toBe('not json');
    expect(loadCode(s, 'response').notice).toBeUndefined();
  });
  it('names its starter and its file', () => {
    expect(starterFor('wallVector', 'csharp')).toBe(CSHARP_STARTERS.wallVector);
    expect(starterFor('wallVector', 'javascript')).toBe(STARTERS.wallVector);
    expect(fileFor('wallVector', 'csharp')).toBe('Wall2D.cs');
    expect(fileFor('updateOrder', 'csharp')).toBe('PongBall.cs');
    expect(fileFor('isColliding', 'javascript')).toBe('isCollidingWith.ts');
    expect(languageOfFile('Ball2D.cs')).toBe('csharp');
    expect(languageOfFile('BALL2D.CS')).toBe('csharp');
    expect(languageOfFile('wallVector.ts')).toBe('javascript');
    expect(languageOfFile('notes.txt')).toBeNull();
  });
});

describe('Share links carry the languages', () => {
  it('round-trips the C# tabs; JavaScript tabs are not named', () => {
    const sources = { response: 'public class Table2D {}', wallVector: 'function wallVector() {}' };
    const hash = shareHash(sources, { response: 'csharp', wallVector: 'javascript' });
    expect(readShared(hash)).toEqual({ kind: 'ok', sources, languages: { response: 'csharp' } });
  });
  it('a link without languages (all JavaScript, or made before C#) reads as JavaScript', () => {
    const sources = { response: 'function collisionResponse(vi) { return vi; }' };
    expect(readShared(shareHash(sources))).toEqual({ kind: 'ok', sources });
  });
  it('a language that is not one, or for a tab the link does not carry, is left out', () => {
    const payload = {
      v: 1,
      sources: { response: 'x' },
      languages: { response: 'cobol', wallVector: 'csharp', nope: 'csharp' },
    };
    const hash = `#code=${compressToEncodedURIComponent(JSON.stringify(payload))}`;
    expect(readShared(hash)).toEqual({ kind: 'ok', sources: { response: 'x' } });
    const notObject = { v: 1, sources: { response: 'x' }, languages: 'csharp' };
    expect(readShared(`#code=${compressToEncodedURIComponent(JSON.stringify(notObject))}`)).toEqual(
      { kind: 'ok', sources: { response: 'x' } },
    );
  });
});

describe('the tabs Download for Unity exports', () => {
  it('this page’s editors over what is saved; untouched starters and empty tabs left out', () => {
    const s = memory();
    saveLanguage(s, 'isColliding', 'csharp');
    saveCode(s, 'isColliding', 'public class Ball2D {}', 'csharp');
    saveCode(s, 'isColliding', 'function isCollidingWith() {}'); // the other language: not used
    saveCode(s, 'boundary', STARTERS.boundary); // a starter, never written
    const tabs = tabsForUnity(s, {
      response: { source: 'public class Table2D {}', language: 'csharp' },
      wallVector: { source: CSHARP_STARTERS.wallVector, language: 'csharp' },
    });
    expect(tabs).toEqual({
      isColliding: { source: 'public class Ball2D {}', language: 'csharp' },
      response: { source: 'public class Table2D {}', language: 'csharp' },
    });
  });
});
