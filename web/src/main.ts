// The Swatch web client: wires the capture form, the progress, the maps, the 3D preview and the
// exports together. `window.__swatch` is a read-only view of what happened, for the browser test.

import './style.css';
import { Api, type Capture, type Material } from './api/client';
import { CaptureForm, type CaptureRequest } from './capture-form';
import { apiBase, loadKey } from './config';
import { Status, byId } from './dom';
import { ExportsView } from './exports';
import { MapsView } from './maps-view';
import { Preview } from './preview3d';
import { ProgressView, type Transport, follow } from './progress';

/** Side of the maps shown and used as textures. */
const MAP_SIZE = 512;

interface TestHook {
  /** Progress updates shown before the capture ended. */
  progressEvents: number;
  transport: Transport | null;
  state: string | null;
  materialId: string | null;
  signedUrlsUsed: boolean;
  previewReady: boolean;
  frames: number;
  lastError: string | null;
}

declare global {
  interface Window {
    __swatch: TestHook;
  }
}

const hook: TestHook = {
  progressEvents: 0,
  transport: null,
  state: null,
  materialId: null,
  signedUrlsUsed: false,
  previewReady: false,
  frames: 0,
  lastError: null,
};
window.__swatch = hook;

const status = new Status(byId('status'));
let api: Api;
try {
  api = new Api(apiBase(), () => form.currentKey() || loadKey());
} catch (e) {
  status.error(e);
  throw e;
}

const progress = new ProgressView();
const maps = new MapsView(api);
const exportsView = new ExportsView(api, status);
const result = byId('result');
const previewBox = byId('preview');
const previewNote = byId('preview-note');
let preview: Preview | null = null;
let running: { id: string | null; abort: AbortController } | null = null;

const form = new CaptureForm(api, status, (r) => void capture(r), () => void cancel());

function fail(e: unknown): void {
  if (e instanceof DOMException && e.name === 'AbortError') return;
  hook.lastError = e instanceof Error ? e.message : String(e);
  status.error(e);
}

async function capture(request: CaptureRequest): Promise<void> {
  if (running) return;
  const abort = new AbortController();
  running = { id: null, abort };
  form.setBusy(true);
  status.info('Uploading the photo…');
  progress.reset();
  Object.assign(hook, { progressEvents: 0, transport: null, state: 'uploading', materialId: null, previewReady: false, lastError: null });
  try {
    const accepted = await api.submit(request.photo, request.options);
    running.id = accepted.id;
    status.info('Queued; fitting the material to the photo…');
    const onUpdate = (c: Capture, via: Transport): void => {
      progress.show(c, via);
      Object.assign(hook, { progressEvents: progress.updates, transport: via, state: c.state });
    };
    const done = await follow(api, accepted, onUpdate, abort.signal);
    if (done.state !== 'succeeded' || !done.result) {
      const why = done.state === 'cancelled' ? 'The capture was cancelled.' : `The capture ${done.state}: ${done.error ?? 'no reason given'}`;
      throw new Error(why);
    }
    status.info('Drawing the maps…');
    await showMaterial(await api.material(done.result.material));
    status.clear();
  } catch (e) {
    fail(e);
  } finally {
    running = null;
    form.setBusy(false);
  }
}

async function cancel(): Promise<void> {
  const r = running;
  if (!r) return;
  r.abort.abort(new DOMException('cancelled', 'AbortError'));
  if (r.id) {
    try {
      progress.show(await api.cancel(r.id), 'polling');
    } catch (e) {
      fail(e);
    }
  }
  status.info('Cancelled.');
}

async function showMaterial(material: Material): Promise<void> {
  hook.materialId = material.id;
  result.hidden = false;
  const loss = material.loss == null ? '' : `, final loss ${material.loss.toPrecision(4)}`;
  const summary = byId('material-summary');
  const kinds = material.patterns.map((p) => p.kind).join(', ');
  summary.textContent = `${material.blob_bytes} B blob, fitted at ${material.resolution} px${loss}; patterns ${kinds}`;
  summary.title = `${material.id}: ${material.pattern_spec}`;
  exportsView.show(material);
  const { urls, signed } = await maps.urls(material, MAP_SIZE);
  hook.signedUrlsUsed = signed;
  await maps.show(urls);
  if (!preview) {
    try {
      preview = new Preview(previewBox);
    } catch (e) {
      previewNote.textContent = `No 3D preview: this browser has no WebGL (${e instanceof Error ? e.message : e}).`;
      previewNote.hidden = false;
      return;
    }
    bindLightControls(preview);
  }
  await preview.show(urls);
  hook.previewReady = true;
  previewBox.dataset.ready = 'true';
}

function bindLightControls(p: Preview): void {
  const az = byId('light-azimuth', HTMLInputElement);
  const el = byId('light-elevation', HTMLInputElement);
  const power = byId('light-intensity', HTMLInputElement);
  const relief = byId('relief', HTMLInputElement);
  const light = (): void => {
    p.setLight({ azimuth: az.valueAsNumber, elevation: el.valueAsNumber, intensity: power.valueAsNumber });
    hook.frames = p.frames;
  };
  for (const input of [az, el, power]) input.addEventListener('input', light);
  relief.addEventListener('input', () => p.setRelief(relief.valueAsNumber));
  light();
  p.setRelief(relief.valueAsNumber);
  // Keep the hook's frame count current.
  new MutationObserver(() => (hook.frames = p.frames)).observe(previewBox, { attributes: true, attributeFilter: ['data-frames'] });
}

if (form.hasKey()) form.loadCatalogue().catch(fail);
