// Where the API is (the page's origin, or `?api=http://host:port`) and the API key (kept in
// localStorage).

const KEY_ITEM = 'swatch.apiKey';

/** The API's base URL, without a trailing slash. */
export function apiBase(location: Location = window.location): string {
  const override = new URLSearchParams(location.search).get('api');
  if (!override) return location.origin;
  const url = new URL(override, location.href);
  if (url.protocol !== 'http:' && url.protocol !== 'https:') {
    throw new Error(`?api= must be an http(s) URL, got ${override}`);
  }
  return (url.origin + url.pathname).replace(/\/+$/, '');
}

/** The stored API key, or an empty string. */
export function loadKey(): string {
  try {
    return localStorage.getItem(KEY_ITEM) ?? '';
  } catch {
    return '';
  }
}

/** Stores (or, when empty, forgets) the API key. */
export function saveKey(key: string): void {
  try {
    if (key) localStorage.setItem(KEY_ITEM, key);
    else localStorage.removeItem(KEY_ITEM);
  } catch {
    // Private mode: the key lives only in the field.
  }
}
