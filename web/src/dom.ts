// Small DOM helpers shared by the views.

/** The element with this id, of the expected type (a missing one is a bug in index.html). */
export function byId<T extends HTMLElement = HTMLElement>(id: string, type?: new () => T): T {
  const el = document.getElementById(id);
  if (!el || (type && !(el instanceof type))) throw new Error(`#${id} is missing from the page`);
  return el as T;
}

/** A new element with attributes and children. */
export function h<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  attrs: Record<string, string> = {},
  ...children: (Node | string)[]
): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
  el.append(...children);
  return el;
}

/** Object URLs made for one purpose, revoked together when replaced. */
export class ObjectUrls {
  private urls: string[] = [];

  add(blob: Blob): string {
    const url = URL.createObjectURL(blob);
    this.urls.push(url);
    return url;
  }

  revokeAll(): void {
    for (const url of this.urls) URL.revokeObjectURL(url);
    this.urls = [];
  }
}

/** The status line: progress notes, and errors shown plainly. */
export class Status {
  private readonly el: HTMLElement;

  constructor(el: HTMLElement) {
    this.el = el;
  }

  info(text: string): void {
    this.show(text, false);
  }

  error(e: unknown): void {
    this.show(e instanceof Error ? e.message : String(e), true);
  }

  clear(): void {
    this.el.hidden = true;
    this.el.textContent = '';
  }

  private show(text: string, error: boolean): void {
    this.el.textContent = text;
    this.el.classList.toggle('error', error);
    this.el.setAttribute('role', error ? 'alert' : 'status');
    this.el.hidden = false;
  }
}
