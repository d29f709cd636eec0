/**
 * The worksheet construction as a PNG for a report (issue 14, item 5): the scene canvas, the
 * bounce inset and the live numbers drawn into one image (canvas.toBlob), at the canvases' own
 * device pixels.
 */
import type { SideRow } from './controller';

export type ExportParts = Readonly<{
  scene: HTMLCanvasElement;
  inset: HTMLCanvasElement | null;
  title: string;
  rows: readonly SideRow[];
  note: string;
}>;

/** Draws the parts into a new canvas: the scene on the left, the inset and numbers beside it. */
export function composeExport(doc: Document, parts: ExportParts): HTMLCanvasElement {
  const k = parts.scene.clientWidth > 0 ? parts.scene.width / parts.scene.clientWidth : 1;
  const pad = Math.round(16 * k);
  const font = Math.round(18 * k);
  const line = Math.round(font * 1.45);
  const colW = Math.round(440 * k);
  const inset = parts.inset && parts.inset.width > 0 ? parts.inset : null;
  const insetH = inset ? Math.round((inset.height * colW) / inset.width) : 0;
  const textH = (parts.rows.length + 2) * line + pad;
  const out = doc.createElement('canvas');
  out.width = parts.scene.width + colW + 3 * pad;
  out.height = Math.max(parts.scene.height, insetH + textH + pad) + 2 * pad + line;
  const ctx = out.getContext('2d');
  if (!ctx) throw new Error('This browser cannot draw the image (no 2D canvas).');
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
  ctx.font = `500 ${Math.round(font * 0.8)}px system-ui, sans-serif`;
  ctx.fillStyle = '#a9b6c9';
  ctx.fillText(parts.note, x, y + line / 2);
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
