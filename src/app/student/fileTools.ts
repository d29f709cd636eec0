/**
 * The panel's file tools: Download (the tab's code, named after its function, `wallVector.ts`,
 * or in C# after its Unity script, `Wall2D.cs`), Load (a file into the tab, refused with the
 * limit when it is too big to be one function's code, never run until Run; a `.cs` file makes
 * the tab C#, a `.ts` or `.js` file JavaScript) and Share link (the code and each tab's language
 * in the address hash; whoever opens it sees the code before it runs).
 */
import { EXERCISE_INFO, type Exercise } from '../../student/exercises';
import { MAX_SOURCE } from '../../student/program';
import { el } from '../dom';
import type { CodeEditor } from './editor';
import { shareHash } from './store';
import { fileFor, languageOfFile } from './language';
import type { TabLanguages } from './tabLanguage';

export type FileToolsContext = Readonly<{
  button(text: string, onClick: () => void): HTMLElement;
  fileInput: HTMLInputElement;
  notice: HTMLElement;
  say(text: string): void;
  current(): Exercise;
  editor(): CodeEditor;
  sources(): Partial<Record<Exercise, string>>;
  langs: TabLanguages;
}>;

export function fileTools(ctx: FileToolsContext) {
  const { button, fileInput, notice, say } = ctx;
  const download = button('Download .ts', () => {
    const blob = new Blob([ctx.editor().text()], { type: 'text/plain' });
    const name = fileFor(ctx.current(), ctx.langs.of(ctx.current()));
    const a = el('a', { attrs: { href: URL.createObjectURL(blob), download: name } });
    a.click();
    setTimeout(() => URL.revokeObjectURL(a.getAttribute('href')!), 1000);
  });
  const load = button('Load .ts', () => fileInput.click());
  // The buttons name the tab's file type; Load takes either (a .cs file makes the tab C#).
  ctx.langs.onShow((language) => {
    const ext = language === 'csharp' ? '.cs' : '.ts';
    download.textContent = `Download ${ext}`;
    load.textContent = `Load ${ext}`;
  });
  fileInput.addEventListener('change', () => {
    const file = fileInput.files?.[0];
    fileInput.value = '';
    if (!file) return;
    if (file.size > MAX_SOURCE)
      return say(
        `${file.name} is too big (${Math.round(file.size / 1000)} KB) to be code for one function: the limit is ${Math.round(MAX_SOURCE / 1000)} KB.`,
      );
    const into = ctx.current();
    file.text().then(
      (text) => {
        const language = languageOfFile(file.name);
        ctx.langs.put(into, language ?? ctx.langs.of(into), text);
        say(
          `Loaded ${file.name} into ${EXERCISE_INFO[into].title}${language === 'csharp' ? ' (C#)' : ''}. Press Run to check it.`,
        );
      },
      () => say(`${file.name} could not be read.`),
    );
  });
  const share = button('Share link', () => {
    const url = `${location.href.split('#')[0]}${shareHash(ctx.sources(), ctx.langs.all())}`;
    const field = el('input', {
      className: 'code-share',
      attrs: { type: 'text', readonly: '', value: url, 'aria-label': 'Share link' },
    }) as HTMLInputElement;
    notice.replaceChildren(
      el('p', {
        text: 'Copy this link: it holds your code (whoever opens it sees the code before it runs).',
      }),
      field,
    );
    field.select();
    navigator.clipboard?.writeText(url).then(
      () => say('Link copied.'),
      () => say('Select the link and copy it.'),
    );
  });
  return { download, load, share };
}
