// The capture form: API key, photo (file or camera), material class or pattern list (from the
// catalogue, with previews), resolution, iterations and seed, checked against the contract's
// bounds before anything is sent.

import type { Api, CaptureOptions, Catalogue, MaterialClass, Pattern } from './api/client';
import { loadKey, saveKey } from './config';
import { ObjectUrls, type Status, byId, h } from './dom';

const LIMITS = __CAPTURE_LIMITS__;
/** Most patterns in one list (CaptureOptions.patterns maxItems). */
const MAX_PATTERNS = 16;
/** Side of the pattern previews, in pixels. */
const PREVIEW_SIZE = 96;

export interface CaptureRequest {
  photo: File;
  options: CaptureOptions;
}

export class CaptureForm {
  private readonly api: Api;
  private readonly form = byId('capture-form', HTMLFormElement);
  private readonly key = byId('api-key', HTMLInputElement);
  private readonly photoFile = byId('photo-file', HTMLInputElement);
  private readonly photoCamera = byId('photo-camera', HTMLInputElement);
  private readonly photoName = byId('photo-name');
  private readonly photoPreview = byId('photo-preview', HTMLImageElement);
  private readonly classSelect = byId('material-class', HTMLSelectElement);
  private readonly classPatterns = byId('class-patterns');
  private readonly classPanel = byId('class-panel');
  private readonly patternsPanel = byId('patterns-panel');
  private readonly kindList = byId('pattern-kinds', HTMLUListElement);
  private readonly resolution = byId('resolution', HTMLInputElement);
  private readonly iterations = byId('iterations', HTMLInputElement);
  private readonly seed = byId('seed', HTMLInputElement);
  private readonly submitButton = byId('submit', HTMLButtonElement);
  private readonly cancelButton = byId('cancel', HTMLButtonElement);
  private readonly previews = new ObjectUrls();
  private photo: File | null = null;
  private catalogue: Catalogue | null = null;
  private previewsLoaded = false;

  constructor(
    api: Api,
    status: Status,
    onSubmit: (r: CaptureRequest) => void,
    onCancel: () => void,
  ) {
    this.api = api;
    byId('api-base').textContent = api.base;
    this.key.value = loadKey();
    this.key.addEventListener('input', () => saveKey(this.key.value.trim()));
    this.key.addEventListener('change', () => {
      this.loadCatalogue().then(
        () => status.clear(),
        (e: unknown) => status.error(e),
      );
    });

    bound(this.resolution, LIMITS.resolution);
    bound(this.iterations, LIMITS.iterations);
    bound(this.seed, LIMITS.seed);

    for (const input of [this.photoFile, this.photoCamera]) {
      input.addEventListener('change', () => {
        const file = input.files?.[0];
        if (file) this.setPhoto(file);
      });
    }
    for (const radio of this.form.querySelectorAll<HTMLInputElement>('input[name=mode]')) {
      radio.addEventListener('change', () => this.showMode());
    }
    this.classSelect.addEventListener('change', () => this.showClassPatterns());
    this.form.addEventListener('submit', (e) => {
      e.preventDefault();
      let request: CaptureRequest;
      try {
        request = this.request();
      } catch (err) {
        status.error(err);
        return;
      }
      onSubmit(request);
    });
    this.cancelButton.addEventListener('click', onCancel);
  }

  hasKey(): boolean {
    return this.key.value.trim() !== '';
  }

  currentKey(): string {
    return this.key.value.trim();
  }

  /** Loads the catalogue (classes and pattern kinds); needs the key. */
  async loadCatalogue(): Promise<void> {
    if (!this.hasKey()) return;
    const catalogue = await this.api.catalogue();
    this.catalogue = catalogue;
    const chosen = this.classSelect.value;
    this.classSelect.replaceChildren(
      ...catalogue.classes.map((c) => h('option', { value: c.class }, c.class)),
    );
    if (chosen && catalogue.classes.some((c) => c.class === chosen)) this.classSelect.value = chosen;
    this.showClassPatterns();
    this.previews.revokeAll();
    this.previewsLoaded = false;
    this.kindList.replaceChildren(
      ...catalogue.kinds.map((k) => {
        const box = h('input', { type: 'checkbox', value: k.name, id: `kind-${k.name}` });
        const img = h('img', { alt: `${k.name} preview`, width: '96', height: '96' });
        img.dataset.kind = k.name;
        return h(
          'li',
          {},
          h('label', { for: `kind-${k.name}` }, box, img, h('strong', {}, k.name), ` (${k.role})`),
          h('small', { class: 'muted' }, k.description),
        );
      }),
    );
    if (this.mode() === 'patterns') void this.loadPreviews();
  }

  /** Disables the form while a capture runs; shows the cancel button. */
  setBusy(busy: boolean): void {
    this.submitButton.disabled = busy;
    this.submitButton.textContent = busy ? 'Capturing…' : 'Capture';
    this.cancelButton.hidden = !busy;
  }

  private mode(): 'class' | 'patterns' {
    const checked = this.form.querySelector<HTMLInputElement>('input[name=mode]:checked');
    return checked?.value === 'patterns' ? 'patterns' : 'class';
  }

  private showMode(): void {
    const patterns = this.mode() === 'patterns';
    this.patternsPanel.hidden = !patterns;
    this.classPanel.hidden = patterns;
    if (patterns) void this.loadPreviews();
  }

  private showClassPatterns(): void {
    const c = this.catalogue?.classes.find((c) => c.class === this.classSelect.value);
    this.classPatterns.textContent = c
      ? `Class patterns: ${c.patterns.map((p) => p.kind).join(', ')}, raced against sets proposed from the photo`
      : '';
    this.classPatterns.title = c?.pattern_spec ?? '';
  }

  /** Fetches each kind's preview once, with the key (images cannot send it). */
  private async loadPreviews(): Promise<void> {
    if (this.previewsLoaded || !this.catalogue) return;
    this.previewsLoaded = true;
    const imgs = this.kindList.querySelectorAll<HTMLImageElement>('img[data-kind]');
    await Promise.all(
      [...imgs].map(async (img) => {
        try {
          img.src = this.previews.add(await this.api.patternPreview(img.dataset.kind ?? '', PREVIEW_SIZE));
        } catch (e) {
          img.alt = `${img.dataset.kind} preview unavailable: ${e instanceof Error ? e.message : e}`;
        }
      }),
    );
  }

  private setPhoto(file: File): void {
    this.photo = file;
    this.photoName.textContent = `${file.name || 'photo'} (${(file.size / 1e6).toFixed(1)} MB)`;
    if (this.photoPreview.src.startsWith('blob:')) URL.revokeObjectURL(this.photoPreview.src);
    this.photoPreview.src = URL.createObjectURL(file);
    this.photoPreview.hidden = false;
  }

  /** The request, or an Error saying which field is wrong. */
  private request(): CaptureRequest {
    if (!this.hasKey()) throw new Error('Enter the API key first.');
    if (!this.photo) throw new Error('Choose or take a photo first.');
    const options: CaptureOptions = {
      resolution: integer(this.resolution, 'Resolution', LIMITS.resolution),
      iterations: integer(this.iterations, 'Iterations', LIMITS.iterations),
      seed: integer(this.seed, 'Seed', LIMITS.seed),
    };
    if (this.mode() === 'class') {
      if (this.classSelect.value) options.class = this.classSelect.value as MaterialClass;
    } else {
      const kinds = [...this.kindList.querySelectorAll<HTMLInputElement>('input:checked')].map(
        (b) => b.value,
      );
      if (kinds.length === 0) throw new Error('Pick at least one pattern, or capture by class.');
      if (kinds.length > MAX_PATTERNS) throw new Error(`Pick at most ${MAX_PATTERNS} patterns.`);
      options.patterns = kinds.map((kind): Pattern => ({ kind }));
    }
    return { photo: this.photo, options };
  }
}

/** Sets an input's bounds and default from the contract. */
function bound(input: HTMLInputElement, b: Bounds): void {
  input.min = String(b.min);
  // Seeds reach 2^64 - 1, past what a number input holds exactly; leave them unbounded above.
  if (b.max <= Number.MAX_SAFE_INTEGER) input.max = String(b.max);
  input.step = String(b.step);
  input.value = String(b.default);
}

function integer(input: HTMLInputElement, name: string, b: Bounds): number {
  const raw = input.value.trim();
  const v = raw === '' ? b.default : Number(raw);
  const max = Math.min(b.max, Number.MAX_SAFE_INTEGER);
  if (!Number.isInteger(v) || v < b.min || v > max || v % b.step !== 0) {
    const step = b.step > 1 ? `, a multiple of ${b.step}` : '';
    throw new Error(`${name} must be a whole number from ${b.min} to ${max}${step}.`);
  }
  return v;
}
