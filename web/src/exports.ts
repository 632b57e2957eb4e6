// Download links for the exports (glb, gltf, mtlx, zip) with the chosen preset and map size:
// the signed URLs (refreshed when about to expire) when the server hands them out, else a
// fetch with the key into an object URL.

import {
  type Api,
  EXPORT_FORMATS,
  type ExportFormat,
  type ExportPreset,
  type Material,
  signedValid,
} from './api/client';
import { ObjectUrls, type Status, byId, h } from './dom';

const LABELS: Record<ExportFormat, [string, string, string]> = {
  glb: ['GLB', 'binary glTF, textures inside', 'glb'],
  gltf: ['glTF', 'JSON glTF, textures embedded', 'gltf'],
  mtlx: ['MaterialX', 'zip of a .mtlx document and its textures', 'mtlx.zip'],
  zip: ['All maps', 'zip of every map (16-bit height and normal, EXR height), manifest, glTF, MaterialX', 'zip'],
};

export class ExportsView {
  private readonly api: Api;
  private readonly status: Status;
  private readonly list = byId('exports', HTMLUListElement);
  private readonly preset = byId('export-preset', HTMLSelectElement);
  private readonly size = byId('export-size', HTMLSelectElement);
  private readonly blobs = new ObjectUrls();
  private material: Material | null = null;

  constructor(api: Api, status: Status) {
    this.api = api;
    this.status = status;
    this.preset.addEventListener('change', () => this.render());
    this.size.addEventListener('change', () => this.render());
  }

  show(material: Material): void {
    this.material = material;
    this.render();
  }

  private choice(): { preset: ExportPreset; size: number } {
    return { preset: this.preset.value as ExportPreset, size: Number(this.size.value) };
  }

  private render(): void {
    const m = this.material;
    if (!m) return;
    const { preset, size } = this.choice();
    const signed = m.signed as Material['signed'] | undefined;
    this.list.replaceChildren(
      ...EXPORT_FORMATS.map((format) => {
        const [label, what, ext] = LABELS[format];
        const name = `swatch-${m.id.slice(0, 8)}-${preset}.${ext}`;
        const href = signed?.exports?.[format]
          ? this.api.url(signed.exports[format], { preset, size })
          : '#';
        const a = h('a', { href, download: name, id: `export-${format}`, class: 'button' }, label);
        a.dataset.format = format;
        a.dataset.signed = String(href !== '#');
        a.addEventListener('click', (e) => void this.click(e, a, format, name));
        return h('li', {}, a, ' ', h('small', { class: 'muted' }, what));
      }),
    );
  }

  private async click(e: MouseEvent, a: HTMLAnchorElement, format: ExportFormat, name: string): Promise<void> {
    const m = this.material;
    if (!m) return;
    const signed = m.signed as Material['signed'] | undefined;
    // A signed link the browser follows itself (the server answers with an attachment).
    if (a.dataset.signed === 'true' && (a.dataset.fresh === 'true' || signedValid(signed))) return;
    e.preventDefault();
    const { preset, size } = this.choice();
    try {
      if (a.dataset.signed === 'true') {
        // About to expire: fetch fresh signed links and follow the new one.
        this.material = await this.api.material(m.id);
        this.render();
        const fresh = byId(`export-${format}`, HTMLAnchorElement);
        fresh.dataset.fresh = 'true';
        fresh.click();
        return;
      }
      this.status.info(`Preparing the ${format} export…`);
      const blob = await this.api.exportFile(m.id, format, preset, size);
      this.blobs.revokeAll();
      const link = h('a', { href: this.blobs.add(blob), download: name });
      document.body.append(link);
      link.click();
      link.remove();
      this.status.clear();
    } catch (err) {
      this.status.error(err);
    }
  }
}
