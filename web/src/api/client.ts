// The API client: every call goes through openapi-fetch typed with the schema generated from
// openapi.yaml (`scripts/build_web.sh`), so a contract change breaks `tsc`. Failures become an
// ApiError whose message is the problem+json `detail`.

import createClient from 'openapi-fetch';
import type { components, paths } from './schema';

type Schemas = components['schemas'];
export type Accepted = Schemas['Accepted'];
export type Capture = Schemas['Capture'];
export type CaptureOptions = Schemas['CaptureOptions'];
export type Catalogue = Schemas['Catalogue'];
export type Material = Schemas['Material'];
export type MaterialClass = Schemas['MaterialClass'];
export type Pattern = Schemas['Pattern'];
export type Problem = Schemas['Problem'];
export type JobState = Schemas['JobState'];
export type MapName = paths['/v1/materials/{id}/maps/{map}']['get']['parameters']['path']['map'];
type ExportQuery = paths['/v1/materials/{id}/export']['get']['parameters']['query'];
export type ExportFormat = ExportQuery['format'];
export type ExportPreset = NonNullable<ExportQuery['preset']>;

export const MAP_NAMES: readonly MapName[] = ['albedo', 'height', 'roughness', 'normal'];
export const EXPORT_FORMATS: readonly ExportFormat[] = ['glb', 'gltf', 'mtlx', 'zip'];

/** Seconds a plain request may take before the client gives up. */
const REQUEST_TIMEOUT_MS = 60_000;
/** An upload may take longer on a phone connection. */
const UPLOAD_TIMEOUT_MS = 180_000;

/** A failed call: HTTP status (0 when the API could not be reached) and a readable message. */
export class ApiError extends Error {
  readonly status: number;
  constructor(message: string, status: number) {
    super(message);
    this.name = 'ApiError';
    this.status = status;
  }
}

/** The readable part of an error body: a problem's `detail` (else `title`), or the text. */
function describe(body: unknown): string {
  if (body && typeof body === 'object') {
    const p = body as Partial<Problem>;
    if (p.detail) return p.detail;
    if (p.title) return p.title;
  }
  if (typeof body === 'string' && body.trim()) return body.trim().slice(0, 300);
  return '';
}

function failure(body: unknown, response: Response): ApiError {
  const what = describe(body) || response.statusText || 'request failed';
  return new ApiError(`${what} (HTTP ${response.status})`, response.status);
}

/** What openapi-fetch answers. */
interface Outcome<T> {
  data?: T;
  error?: unknown;
  response: Response;
}

export class Api {
  /** The API's base URL, without a trailing slash. */
  readonly base: string;
  private readonly client;

  constructor(base: string, key: () => string) {
    this.base = base;
    this.client = createClient<paths>({ baseUrl: base });
    this.client.use({
      onRequest({ request }) {
        const k = key().trim();
        if (k) request.headers.set('Authorization', `Bearer ${k}`);
        return request;
      },
    });
  }

  /**
   * An absolute URL for a root-relative one the API handed out (links, signed URLs), with
   * `extra` query parameters appended (the query it has, a signature's, is left as it is).
   */
  url(path: string, extra: Record<string, string | number> = {}): string {
    const url = new URL(path, `${this.base}/`).toString();
    const query = new URLSearchParams(Object.entries(extra).map(([k, v]) => [k, String(v)])).toString();
    if (!query) return url;
    return `${url}${url.includes('?') ? '&' : '?'}${query}`;
  }

  private async run<T>(call: () => Promise<Outcome<T>>): Promise<T> {
    let outcome: Outcome<T>;
    try {
      outcome = await call();
    } catch (e) {
      const why = e instanceof Error ? e.message : String(e);
      const timeout = e instanceof DOMException && e.name === 'TimeoutError';
      throw new ApiError(
        timeout
          ? `the API at ${this.base} did not answer in time`
          : `cannot reach the API at ${this.base} (${why}; is it up, and does it allow this origin?)`,
        0,
      );
    }
    const { data, error, response } = outcome;
    if (!response.ok || data === undefined) throw failure(error, response);
    return data;
  }

  catalogue(): Promise<Catalogue> {
    return this.run(() =>
      this.client.GET('/v1/patterns', { signal: AbortSignal.timeout(REQUEST_TIMEOUT_MS) }),
    );
  }

  patternPreview(kind: string, size: number): Promise<Blob> {
    return this.run(() =>
      this.client.GET('/v1/patterns/{kind}/preview', {
        params: { path: { kind }, query: { size } },
        parseAs: 'blob',
        signal: AbortSignal.timeout(REQUEST_TIMEOUT_MS),
      }),
    );
  }

  /** `POST /v1/captures`: the photo and the options as a multipart form. */
  submit(photo: File, options: CaptureOptions): Promise<Accepted> {
    return this.run(() =>
      this.client.POST('/v1/captures', {
        // `format: binary` is typed as a string; the serializer below sends the File.
        body: { photo: photo as unknown as string, options },
        bodySerializer(body) {
          const form = new FormData();
          form.append('photo', photo, photo.name || 'photo.jpg');
          form.append(
            'options',
            new Blob([JSON.stringify(body.options ?? {})], { type: 'application/json' }),
            'options.json',
          );
          return form;
        },
        signal: AbortSignal.timeout(UPLOAD_TIMEOUT_MS),
      }),
    );
  }

  capture(id: string): Promise<Capture> {
    return this.run(() =>
      this.client.GET('/v1/captures/{id}', {
        params: { path: { id } },
        signal: AbortSignal.timeout(REQUEST_TIMEOUT_MS),
      }),
    );
  }

  cancel(id: string): Promise<Capture> {
    return this.run(() =>
      this.client.DELETE('/v1/captures/{id}', {
        params: { path: { id } },
        signal: AbortSignal.timeout(REQUEST_TIMEOUT_MS),
      }),
    );
  }

  material(id: string): Promise<Material> {
    return this.run(() =>
      this.client.GET('/v1/materials/{id}', {
        params: { path: { id } },
        signal: AbortSignal.timeout(REQUEST_TIMEOUT_MS),
      }),
    );
  }

  /** One map as an image, fetched with the key (when the server hands out no signed URLs). */
  map(id: string, map: MapName, size: number): Promise<Blob> {
    return this.run(() =>
      this.client.GET('/v1/materials/{id}/maps/{map}', {
        params: { path: { id, map }, query: { size, format: 'png', normal: 'gl' } },
        parseAs: 'blob',
        signal: AbortSignal.timeout(REQUEST_TIMEOUT_MS),
      }),
    );
  }

  /** An export, fetched with the key (when the server hands out no signed URLs). */
  exportFile(id: string, format: ExportFormat, preset: ExportPreset, size: number): Promise<Blob> {
    return this.run(() =>
      this.client.GET('/v1/materials/{id}/export', {
        params: { path: { id }, query: { format, preset, size } },
        parseAs: 'blob',
        signal: AbortSignal.timeout(UPLOAD_TIMEOUT_MS),
      }),
    );
  }
}

/** True while a signed URL set is usable for at least `marginS` more seconds. */
export function signedValid(signed: { expires_at: string } | undefined | null, marginS = 30): boolean {
  if (!signed) return false;
  const t = Date.parse(signed.expires_at);
  return Number.isFinite(t) && t - Date.now() > marginS * 1000;
}
