/**
 * The worksheet construction as a PNG for a report: the scene canvas, the bounce inset and the
 * live numbers drawn into one image (canvas.toBlob), at the canvases' own device pixels, with
 * the address that reopens the scene written whole under them, wrapped to the image's width (a
 * line cut at the edge, "…ball=3.62131", could not reopen it).
 */
import type { SideRow } from './controller';

export type ExportParts = Readonly<{
  scene: HTMLCanvasElement;
  inset: HTMLCanvasElement | null;
  title: string;
  rows: readonly SideRow[];
  note: string;
}>;

/** Something that measures text, as a 2D context does. */
type Measure = { measureText(text: string): { width: number } };

/**
 * `text` in lines no wider than `width`: broken after a space, '&', ',' or ';' where it can be,
 * else between any two characters (an address has no spaces). Every character is kept, in order.
 */
export function wrapText(m: Measure, text: string, width: number): string[] {
  const lines: string[] = [];
  let line = '';
  let lastBreak = -1; // index in `line` just after the last break character
  for (const ch of text) {
    if (line !== '' && m.measureText(line + ch).width > width) {
      const cut = lastBreak > 0 ? lastBreak : line.length;
      lines.push(line.slice(0, cut));
      line = line.slice(cut);
      lastBreak = -1;
    }
    line += ch;
    if (' &,;'.includes(ch)) lastBreak = line.length;
  }
  if (line !== '') lines.push(line);
  return lines;
}

/** Draws the parts into a new canvas: the scene on the left, the inset and numbers beside it. */
export function composeExport(doc: Document, parts: ExportParts): HTMLCanvasElement {
  const k = parts.scene.clientWidth > 0 ? parts.scene.width / parts.scene.clientWidth : 1;
  const pad = Math.round(16 * k);
  const font = Math.round(18 * k);
  const line = Math.round(font * 1.45);
  const colW = Math.round(440 * k);
  const inset = parts.inset && parts.inset.width > 0 ? parts.inset : null;
  const insetH = inset ? Math.round((inset.height * colW) / inset.width) : 0;
  const textH = parts.rows.length * line + pad;
  const out = doc.createElement('canvas');
  out.width = parts.scene.width + colW + 3 * pad;
  const ctx = out.getContext('2d');
  if (!ctx) throw new Error('This browser cannot draw the image (no 2D canvas).');
  const noteFont = `500 ${Math.round(font * 0.8)}px ui-monospace, monospace`;
  const noteLine = Math.round(font * 0.8 * 1.4);
  ctx.font = noteFont;
  const note = wrapText(ctx, parts.note, out.width - 2 * pad);
  const body = Math.max(parts.scene.height, insetH + textH);
  out.height = pad + line + body + pad + note.length * noteLine + pad; // resets the context
  ctx.fillStyle = '#0a111c';
  ctx.fillRect(0, 0, out.width, out.height);
  ctx.fillStyle = '#e8eef7';
  ctx.font = `700 ${font}px system-ui, sans-serif`;
  ctx.textBaseline = 'middle';
  ctx.fillText(parts.title, pad, pad + line / 2);
  const top = pad + line;
  ctx.drawImage(parts.scene, pad, top);
  const x = parts.scene.width + 2 * pad;
  if (inset) ctx.drawImage(inset, x, top, colW, insetH);
  let y = top + insetH + pad + line / 2;
  for (const r of parts.rows) {
    ctx.font = `700 ${font}px system-ui, sans-serif`;
    ctx.fillStyle = '#e8eef7';
    ctx.fillText(r.name, x, y);
    ctx.font = `500 ${font}px ui-monospace, monospace`;
    ctx.textAlign = 'right';
    ctx.fillText(r.value, x + colW, y);
    ctx.textAlign = 'left';
    y += line;
  }
  ctx.font = noteFont;
  ctx.fillStyle = '#a9b6c9';
  y = top + body + pad + noteLine / 2;
  for (const text of note) {
    ctx.fillText(text, pad, y);
    y += noteLine;
  }
  return out;
}

/** The composed image as PNG bytes. */
export function exportPng(doc: Document, parts: ExportParts): Promise<Blob> {
  const canvas = composeExport(doc, parts);
  return new Promise((resolve, reject) => {
    canvas.toBlob(
      (b) => (b ? resolve(b) : reject(new Error('The browser could not make the PNG.'))),
      'image/png',
    );
  });
}

/** Offers a blob as a download named `name`. */
export function download(doc: Document, blob: Blob, name: string): void {
  const url = URL.createObjectURL(blob);
  const a = doc.createElement('a');
  a.href = url;
  a.download = name;
  doc.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}
