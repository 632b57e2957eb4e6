// The material's four maps: signed URLs when the server hands them out (an <img> and a texture
// loader cannot send the key), else fetched with the key into object URLs.

import { type Api, MAP_NAMES, type MapName, type Material, signedValid } from './api/client';
import { ObjectUrls, byId, h } from './dom';

export type MapUrls = Record<MapName, string>;

const LABELS: Record<MapName, string> = {
  albedo: 'Albedo (sRGB)',
  height: 'Height',
  roughness: 'Roughness',
  normal: 'Normal (OpenGL)',
};

export class MapsView {
  private readonly api: Api;
  private readonly list = byId('maps', HTMLUListElement);
  private readonly blobs = new ObjectUrls();

  constructor(api: Api) {
    this.api = api;
  }

  /** URLs of the maps at `size` pixels; `signed` tells which way they were made. */
  async urls(material: Material, size: number): Promise<{ urls: MapUrls; signed: boolean }> {
    this.blobs.revokeAll();
    const signed = material.signed as Material['signed'] | undefined;
    if (signed && signedValid(signed) && MAP_NAMES.every((m) => signed.maps[m])) {
      const urls = {} as MapUrls;
      for (const m of MAP_NAMES) {
        const extra: Record<string, string | number> = { size, format: 'png' };
        if (m === 'normal') extra.normal = 'gl';
        urls[m] = this.api.url(signed.maps[m] ?? '', extra);
      }
      return { urls, signed: true };
    }
    const blobs = await Promise.all(MAP_NAMES.map((m) => this.api.map(material.id, m, size)));
    const urls = {} as MapUrls;
    MAP_NAMES.forEach((m, i) => {
      urls[m] = this.blobs.add(blobs[i] as Blob);
    });
    return { urls, signed: false };
  }

  /** Shows the maps; resolves once every image loaded (rejects if one fails). */
  show(urls: MapUrls): Promise<void> {
    const loads: Promise<void>[] = [];
    this.list.replaceChildren(
      ...MAP_NAMES.map((m) => {
        const img = h('img', { alt: `${LABELS[m]} map`, width: '256', height: '256', crossorigin: 'anonymous' });
        img.dataset.map = m;
        loads.push(
          new Promise((resolve, reject) => {
            img.onload = () => resolve();
            img.onerror = () => reject(new Error(`the ${m} map did not load`));
          }),
        );
        img.src = urls[m];
        return h('li', {}, h('figure', {}, img, h('figcaption', {}, LABELS[m])));
      }),
    );
    return Promise.all(loads).then(() => undefined);
  }
}
