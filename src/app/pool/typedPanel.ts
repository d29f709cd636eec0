/**
 * "Type the numbers": the ball's position and velocity and the wall's ends
 * as boxes beside the scene, applied with Apply (or Enter); a bad box gets an inline message and
 * the scene is left as it was. Also "Save image" (a PNG with the numbers drawn in) and "Print".
 */
import {
  createWorksheet,
  readTypedScene,
  TYPED_FIELDS,
  type TypedField,
} from '../../sim/worksheet';
import { fmt } from '../../render/overlays/draw';
import { el } from '../dom';
import { download, exportPng } from './exportImage';
import type { PoolPage } from './page';

const ROWS: readonly (readonly [string, TypedField, TypedField])[] = [
  ['ball position', 'ballX', 'ballY'],
  ['ball velocity', 'vX', 'vY'],
  ['wall bottom (a)', 'aX', 'aY'],
  ['wall top (b)', 'bX', 'bY'],
];

export function mountTypedPanel(into: HTMLElement, page: PoolPage, doc: Document = document): void {
  const boxes = new Map<TypedField, HTMLInputElement>();
  const rows = ROWS.map(([name, fx, fy]) => {
    const box = (f: TypedField, axis: string) => {
      const i = el('input', {
        attrs: {
          type: 'text',
          inputmode: 'decimal',
          autocomplete: 'off',
          size: '6',
          'aria-label': `${name} ${axis}`,
          'data-typed': f,
        },
      });
      boxes.set(f, i);
      return i;
    };
    return el('div', { className: 'pool-typed-row' }, [
      el('span', { text: name }),
      el('span', {}, ['(', box(fx, 'x'), ', ', box(fy, 'y'), ')']),
    ]);
  });
  const apply = el('button', { className: 'primary', text: 'Apply', attrs: { type: 'submit' } });
  const fill = el('button', { text: 'Read from the scene', attrs: { type: 'button' } });
  const message = el('p', {
    className: 'pool-typed-message',
    attrs: { 'aria-live': 'polite', 'data-typed-message': '' },
  });
  const form = el('form', { attrs: { 'aria-label': 'Type the numbers' } }, [
    ...rows,
    el('div', { className: 'toolbar' }, [apply, fill]),
    message,
  ]);
  const save = el('button', {
    text: 'Save image (PNG)',
    attrs: { type: 'button', id: 'save-png' },
  });
  const print = el('button', { text: 'Print', attrs: { type: 'button', id: 'print' } });
  const details = el('details', { className: 'panel pool-typed', attrs: { id: 'typed' } }, [
    el('summary', { text: 'Type the numbers · save · print' }),
    form,
    el('div', { className: 'toolbar pool-typed-out' }, [save, print]),
  ]);
  into.append(details);

  const readScene = (): void => {
    const s = page.worksheet.state;
    const v: Record<TypedField, number> = {
      ballX: s.ball.position.x,
      ballY: s.ball.position.y,
      vX: s.ball.velocity.x,
      vY: s.ball.velocity.y,
      aX: s.wall.a.x,
      aY: s.wall.a.y,
      bX: s.wall.b.x,
      bY: s.wall.b.y,
    };
    for (const f of TYPED_FIELDS) {
      const b = boxes.get(f)!;
      b.value = fmt(v[f], 3).replace(/\.?0+$/, '') || '0';
      b.removeAttribute('aria-invalid');
    }
  };
  details.addEventListener('toggle', () => {
    if (details.open) readScene();
  });
  fill.addEventListener('click', () => {
    readScene();
    message.textContent = '';
  });
  form.addEventListener('submit', (e) => {
    e.preventDefault();
    const s = page.worksheet.state;
    const text = Object.fromEntries(TYPED_FIELDS.map((f) => [f, boxes.get(f)!.value])) as Record<
      TypedField,
      string
    >;
    const r = readTypedScene(text, s.table, s.ball.radius);
    for (const f of TYPED_FIELDS) {
      const bad = !r.ok && r.errors[f] !== undefined;
      if (bad) boxes.get(f)!.setAttribute('aria-invalid', 'true');
      else boxes.get(f)!.removeAttribute('aria-invalid');
    }
    if (!r.ok) {
      message.dataset.kind = 'error';
      message.textContent = r.message;
      return;
    }
    if (page.scene() !== 'worksheet') page.setScene('worksheet');
    page.worksheet.load(
      createWorksheet({
        ball: r.scene.ball,
        velocity: r.scene.velocity,
        radius: s.ball.radius,
        wall: r.scene.wall,
        walls: s.walls,
        method: s.method,
        substeps: s.substeps,
        dt: s.dt,
        table: s.table,
      }),
    );
    page.changed();
    message.dataset.kind = 'ok';
    message.textContent = 'Applied.';
  });
  save.addEventListener('click', () => {
    const w = page.worksheet;
    exportPng(doc, {
      scene: page.canvas,
      inset: page.scene() === 'worksheet' ? page.inset : null,
      title: 'Ricochet · worksheet wall: vf = vi + 2·proj(−vi, n)',
      rows: w.frame(true).rows,
      note: location.href,
    }).then(
      (blob) => download(doc, blob, 'ricochet-construction.png'),
      (err: unknown) => {
        message.dataset.kind = 'error';
        message.textContent = `No image: ${String((err as Error).message ?? err)}`;
      },
    );
  });
  print.addEventListener('click', () => window.print());
}
