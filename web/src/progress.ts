// A capture's live progress: the signed event stream (`EventSource`, events `progress` and
// `done` carrying the Capture JSON) when the server hands one out, else polling
// `GET /v1/captures/{id}` once a second; and the view (state, iteration/total, loss, ETA, bar).

import { type Accepted, type Api, ApiError, type Capture, type JobState, signedValid } from './api/client';
import { byId } from './dom';

export type Transport = 'events' | 'polling';
export type OnUpdate = (capture: Capture, via: Transport) => void;

const POLL_MS = 1000;
/** Consecutive failed polls tolerated before giving up. */
const POLL_RETRIES = 5;
/** Event streams reopened (with fresh signed URLs) before falling back to polling. */
const STREAM_REOPENS = 3;

const TERMINAL: readonly JobState[] = ['succeeded', 'failed', 'cancelled'];

export function isTerminal(c: Pick<Capture, 'state'>): boolean {
  return TERMINAL.includes(c.state);
}

/** Follows a capture until it ends; resolves with its terminal state. */
export async function follow(
  api: Api,
  accepted: Accepted,
  onUpdate: OnUpdate,
  signal: AbortSignal,
): Promise<Capture> {
  let signed = accepted.signed as Accepted['signed'] | undefined;
  for (let opened = 0; opened < STREAM_REOPENS && signedValid(signed, 5) && signed; opened++) {
    const done = await stream(api.url(signed.events), onUpdate, signal);
    if (done) return done;
    // The stream broke (network, expiry): look at the capture and go on from there.
    const now = await api.capture(accepted.id);
    if (isTerminal(now)) {
      onUpdate(now, 'polling');
      return now;
    }
    signed = now.signed as Capture['signed'] | undefined;
  }
  return poll(api, accepted.id, onUpdate, signal);
}

/** Reads the event stream; the terminal capture, or null when the stream broke first. */
function stream(url: string, onUpdate: OnUpdate, signal: AbortSignal): Promise<Capture | null> {
  return new Promise((resolve, reject) => {
    const source = new EventSource(url);
    const end = (): void => {
      source.close();
      signal.removeEventListener('abort', abort);
    };
    const abort = (): void => {
      end();
      reject(signal.reason);
    };
    signal.addEventListener('abort', abort);
    const parse = (e: MessageEvent<string>): Capture | null => {
      try {
        return JSON.parse(e.data) as Capture;
      } catch {
        return null;
      }
    };
    source.addEventListener('progress', (e) => {
      const c = parse(e);
      if (c) onUpdate(c, 'events');
    });
    source.addEventListener('done', (e) => {
      const c = parse(e);
      end();
      if (c) {
        onUpdate(c, 'events');
        resolve(c);
      } else {
        resolve(null);
      }
    });
    source.addEventListener('error', (e) => {
      end();
      // The server's own `error` event carries a problem; a connection failure carries nothing.
      if (e instanceof MessageEvent && typeof e.data === 'string' && e.data) {
        let detail = e.data;
        try {
          detail = (JSON.parse(e.data) as { detail?: string }).detail ?? detail;
        } catch {
          // not JSON: show it as it is
        }
        reject(new ApiError(`the progress stream failed: ${detail}`, 500));
      } else {
        resolve(null);
      }
    });
  });
}

async function poll(api: Api, id: string, onUpdate: OnUpdate, signal: AbortSignal): Promise<Capture> {
  let last = '';
  let failures = 0;
  for (;;) {
    signal.throwIfAborted();
    let c: Capture;
    try {
      c = await api.capture(id);
      failures = 0;
    } catch (e) {
      if (++failures > POLL_RETRIES || (e instanceof ApiError && e.status >= 400 && e.status < 500)) {
        throw e;
      }
      await sleep(POLL_MS * failures, signal);
      continue;
    }
    const key = `${c.state}/${c.iteration}/${c.updated_at}`;
    if (key !== last) {
      last = key;
      onUpdate(c, 'polling');
    }
    if (isTerminal(c)) return c;
    await sleep(POLL_MS, signal);
  }
}

function sleep(ms: number, signal: AbortSignal): Promise<void> {
  return new Promise((resolve, reject) => {
    const t = setTimeout(() => {
      signal.removeEventListener('abort', stop);
      resolve();
    }, ms);
    const stop = (): void => {
      clearTimeout(t);
      reject(signal.reason);
    };
    signal.addEventListener('abort', stop, { once: true });
  });
}

/** The progress section. */
export class ProgressView {
  private readonly section = byId('progress');
  private readonly bar = byId('progress-bar', HTMLProgressElement);
  private readonly state = byId('progress-state');
  private readonly iteration = byId('progress-iteration');
  private readonly loss = byId('progress-loss');
  private readonly eta = byId('progress-eta');
  /** Updates shown before the capture ended (the browser test counts them). */
  updates = 0;

  reset(): void {
    this.updates = 0;
    this.section.hidden = false;
    this.section.dataset.updates = '0';
    this.bar.removeAttribute('value');
    this.state.textContent = 'uploading';
    this.iteration.textContent = '—';
    this.loss.textContent = '—';
    this.eta.textContent = '—';
  }

  show(c: Capture, via: Transport): void {
    if (!isTerminal(c)) this.updates++;
    this.section.dataset.updates = String(this.updates);
    this.section.dataset.transport = via;
    this.section.dataset.state = c.state;
    this.state.textContent = c.attempts > 1 ? `${c.state} (attempt ${c.attempts})` : c.state;
    this.iteration.textContent = c.total ? `${c.iteration} / ${c.total}` : String(c.iteration);
    // A terminal capture may not repeat the last loss: keep the one shown.
    if (c.loss != null) this.loss.textContent = c.loss.toPrecision(4);
    else if (!isTerminal(c)) this.loss.textContent = '—';
    this.eta.textContent = isTerminal(c) ? '—' : eta(c.eta_seconds);
    if (c.state === 'succeeded') {
      this.bar.max = 1;
      this.bar.value = 1;
    } else if (c.total > 0 && (c.state === 'running' || c.iteration > 0)) {
      this.bar.max = c.total;
      this.bar.value = Math.min(c.iteration, c.total);
    }
  }
}

function eta(seconds: number | null): string {
  if (seconds == null || !Number.isFinite(seconds)) return '—';
  const s = Math.max(0, Math.round(seconds));
  if (s < 60) return `${s} s`;
  const m = Math.floor(s / 60);
  return m < 60 ? `${m} min ${s % 60} s` : `${Math.floor(m / 60)} h ${m % 60} min`;
}
