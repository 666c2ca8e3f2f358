// Small DOM helpers shared by the page's panels and dialogs (text only, never HTML).
/** `title`: the tooltip ('' for none). */
export function button(label: string, title: string, onClick: () => void): HTMLButtonElement {
  const b = document.createElement('button');
  b.textContent = label;
  if (title) b.title = title;
  b.addEventListener('click', onClick);
  return b;
}
