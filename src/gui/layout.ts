// Applies the layout plan to the page: the stage's mode class and sizes, the canvas's aspect (CSS
// variables read by style.css). Follows window resizes, the editor and panel being shown or hidden,
// and the aspect parameter. Called before the controls are built (the canvas's size is known
// before the first frame); folding the panel on a phone is the caller's, once the panel exists.
import type { App } from '../app/app';
import { aspectRatio, planLayout } from './layout-plan';

export function startLayout(app: App, stage: HTMLElement, editor: HTMLElement, panel: HTMLElement): () => void {
  const apply = (): void => {
    const ratio = aspectRatio(String(app.params.aspect ?? '16:9'));
    const p = planLayout({ width: window.innerWidth, height: window.innerHeight, editorOpen: !editor.hidden, panelShown: !panel.hidden, ratio });
    stage.dataset.mode = p.mode;
    stage.dataset.aspect = ratio ? 'ratio' : 'fill';
    const s = stage.style;
    s.setProperty('--panel-w', `${p.panelW}px`);
    s.setProperty('--editor-w', `${p.editorW}px`);
    s.setProperty('--view-h', `${p.viewH}px`);
    s.setProperty('--ar', String(ratio ?? 1));
  };
  new MutationObserver(apply).observe(editor, { attributes: true, attributeFilter: ['hidden'] });
  new MutationObserver(apply).observe(panel, { attributes: true, attributeFilter: ['hidden'] });
  window.addEventListener('resize', apply);
  apply();
  return apply;
}
