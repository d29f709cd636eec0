/**
 * A small Vite plugin that renders Markdown from docs/ into the built pages at build time (and in
 * the dev server), so the lab's findings are a real page of the site, not a link to a .md file
 * outside the build. In any HTML entry,
 *
 *   <!-- markdown: docs/findings.md -->
 *
 * is replaced by that file's Markdown rendered with `marked` (GitHub-flavoured: tables, code);
 * `<!-- markdown: docs/lab.md shift=1 -->` renders its headings one level lower (# becomes h2),
 * for a document placed under the page's own h1.
 * Paths are relative to the project root and must stay inside docs/. Headings get ids (for links
 * such as findings.html#where-each-method-fails) and every table is wrapped in a scrolling box,
 * so a wide table never makes a phone page wider than its screen. A missing file fails the build
 * with its name, rather than shipping a page with a hole in it.
 */
import { readFileSync } from 'node:fs';
import { relative, resolve, sep } from 'node:path';
import { Marked } from 'marked';
import type { Plugin } from 'vite';

const MARKER = /<!--\s*markdown:\s*([\w./-]+)(?:\s+shift=(\d))?\s*-->/g;

/** A heading's id: lower case, letters and digits joined by '-', as GitHub makes them. */
export function slug(text: string): string {
  return text
    .toLowerCase()
    .replace(/<[^>]*>/g, '')
    .replace(/&[a-z]+;|&#\d+;/g, '')
    .replace(/[^\p{L}\p{N}\s-]/gu, '')
    .trim()
    .replace(/\s+/g, '-');
}

/** The Markdown renderer used for the site: ids on headings, tables in a scroll box. */
export function renderMarkdown(source: string, shift = 0): string {
  const marked = new Marked({ gfm: true });
  marked.use({
    renderer: {
      heading({ tokens, depth }) {
        const inner = this.parser.parseInline(tokens);
        const level = Math.min(6, depth + shift);
        return `<h${level} id="${slug(inner)}">${inner}</h${level}>\n`;
      },
    },
  });
  const html = marked.parse(source, { async: false });
  return html
    .replace(/<table>/g, '<div class="table-scroll"><table>')
    .replace(/<\/table>/g, '</table></div>');
}

/** Replaces every `<!-- markdown: docs/… -->` in `html` with the rendered file. */
export function injectMarkdown(
  html: string,
  root: string,
  onFile?: (file: string) => void,
): string {
  const docs = resolve(root, 'docs');
  return html.replace(MARKER, (_m, path: string, shift?: string) => {
    const file = resolve(root, path);
    const rel = relative(docs, file);
    if (rel.startsWith('..') || rel.includes(`..${sep}`) || !file.endsWith('.md')) {
      throw new Error(`vite-findings: ${path} is not a Markdown file under docs/`);
    }
    onFile?.(file);
    return renderMarkdown(readFileSync(file, 'utf8'), shift ? Number(shift) : 0);
  });
}

export function findingsPlugin(root: string): Plugin {
  return {
    name: 'ricochet-findings',
    transformIndexHtml: {
      order: 'pre',
      handler(html, ctx) {
        return injectMarkdown(html, root, (file) => {
          // In the dev server, editing the Markdown reloads the page.
          ctx.server?.watcher.add(file);
        });
      },
    },
    handleHotUpdate({ file, server }) {
      if (file.endsWith('.md') && file.startsWith(resolve(root, 'docs'))) {
        server.ws.send({ type: 'full-reload' });
      }
    },
  };
}
