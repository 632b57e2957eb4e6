#!/usr/bin/env node
// The browser test of the web client: serves web/dist from its own static server (another
// origin than the API, which must allow it with --cors-origin), drives headless Chromium
// (SwiftShader WebGL) through a whole capture, and checks what a user would see: progress
// updates before the end, a 3D preview that is not blank and changes with the light, and a GLB
// export that the Khronos glTF validator accepts with no errors. Prints one JSON line.
//
//   node tests/browser.mjs --api http://127.0.0.1:8080 --key swk_... --photo PHOTO --out DIR
//       [--web-port 5174] [--resolution 64] [--iterations 20] [--class leather]
//       [--timeout 300] [--chromium /usr/bin/chromium]

import { mkdirSync, mkdtempSync, readFileSync, rmSync, statSync } from 'node:fs';
import { createServer } from 'node:http';
import { tmpdir } from 'node:os';
import { extname, join, normalize, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import validator from 'gltf-validator';
import { chromium } from 'playwright-core';
import { PNG } from 'pngjs';

const WEB = fileURLToPath(new URL('..', import.meta.url));
const DIST = join(WEB, 'dist');
const SPEC = join(WEB, '..', 'openapi.yaml');

/** A blank canvas has no variance; a lit material has plenty. */
const MIN_VARIANCE = 25;
/** Mean absolute difference (0-255, per channel) a light move must cause at least. */
const MIN_LIGHT_CHANGE = 1.5;
const CHROMIUM_ARGS = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--use-gl=swiftshader',
  '--enable-unsafe-swiftshader',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
];

class Failure extends Error {}

function usage(message) {
  console.error(`browser test: ${message}`);
  console.error(
    'usage: node tests/browser.mjs --api URL --key KEY --photo PATH --out DIR [--web-port N] ' +
      '[--resolution 64] [--iterations 20] [--class leather] [--timeout 300] [--chromium PATH]',
  );
  process.exit(2);
}

function parseArgs(argv) {
  const a = {
    api: '',
    key: process.env.SWATCH_API_KEY ?? '',
    photo: '',
    out: '',
    'web-port': '5174',
    resolution: '64',
    iterations: '20',
    class: 'leather',
    timeout: '300',
    chromium: process.env.CHROMIUM ?? '/usr/bin/chromium',
  };
  for (let i = 0; i < argv.length; i++) {
    const name = argv[i].replace(/^--/, '');
    if (!argv[i].startsWith('--') || !(name in a) || argv[i + 1] === undefined) usage(`bad argument ${argv[i]}`);
    a[name] = argv[++i];
  }
  for (const k of ['api', 'key', 'photo', 'out']) if (!a[k]) usage(`--${k} is required`);
  return {
    api: a.api.replace(/\/+$/, ''),
    key: a.key,
    photo: resolve(a.photo),
    out: resolve(a.out),
    webPort: Number(a['web-port']),
    resolution: a.resolution,
    iterations: a.iterations,
    materialClass: a.class,
    timeoutMs: Number(a.timeout) * 1000,
    chromium: a.chromium,
  };
}

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.txt': 'text/plain; charset=utf-8',
  '.yaml': 'application/yaml',
  '.png': 'image/png',
  '.svg': 'image/svg+xml',
};

/** A static server of web/dist (and the spec, for docs.html) on 127.0.0.1:port. */
function serveDist(port) {
  const server = createServer((req, res) => {
    const path = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
    const routes = { '/': 'index.html', '/docs': 'docs.html' };
    let file;
    if (path === '/openapi.yaml') file = SPEC;
    else {
      file = normalize(join(DIST, routes[path] ?? path));
      if (!file.startsWith(DIST + sep)) file = '';
    }
    let body;
    try {
      body = file && statSync(file).isFile() ? readFileSync(file) : null;
    } catch {
      body = null;
    }
    if (!body) {
      res.writeHead(404, { 'Content-Type': 'text/plain' }).end('not found');
      return;
    }
    res.writeHead(200, { 'Content-Type': TYPES[extname(file)] ?? 'application/octet-stream', 'Cache-Control': 'no-store' });
    res.end(body);
  });
  return new Promise((ok, fail) => {
    server.once('error', (e) => fail(new Failure(`cannot serve web/dist on 127.0.0.1:${port}: ${e.message}`)));
    server.listen(port, '127.0.0.1', () => ok(server));
  });
}

/** Runs `fn`, failing with the step's name when it throws or takes longer than `ms`. */
async function step(name, ms, fn) {
  let timer;
  const timeout = new Promise((_, reject) => {
    timer = setTimeout(() => reject(new Failure(`${name}: no result after ${Math.round(ms / 1000)} s`)), ms);
  });
  try {
    return await Promise.race([fn(), timeout]);
  } catch (e) {
    if (e instanceof Failure) throw e;
    throw new Failure(`${name}: ${e instanceof Error ? e.message.split('\n')[0] : e}`);
  } finally {
    clearTimeout(timer);
  }
}

/** Waits for the app's test hook to satisfy `predicate`, failing early on an error it shows. */
async function waitHook(page, predicate, ms) {
  const deadline = Date.now() + ms;
  for (;;) {
    const hook = await page.evaluate(() => ({ ...window.__swatch, status: document.getElementById('status')?.textContent ?? '' }));
    if (predicate(hook)) return hook;
    if (hook.lastError) throw new Failure(`the app shows an error: ${hook.lastError}`);
    if (Date.now() > deadline) throw new Failure(`timed out; the app's state is ${JSON.stringify(hook)}`);
    await new Promise((r) => setTimeout(r, 250));
  }
}

function pixels(buf) {
  const png = PNG.sync.read(buf);
  return { data: png.data, width: png.width, height: png.height };
}

/** Variance of the luminance (0-255). */
function variance({ data }) {
  let sum = 0;
  let sq = 0;
  const n = data.length / 4;
  for (let i = 0; i < data.length; i += 4) {
    const y = 0.2126 * data[i] + 0.7152 * data[i + 1] + 0.0722 * data[i + 2];
    sum += y;
    sq += y * y;
  }
  const mean = sum / n;
  return sq / n - mean * mean;
}

/** Mean absolute difference per colour channel (0-255). */
function meanDifference(a, b) {
  if (a.width !== b.width || a.height !== b.height) throw new Failure('the two preview screenshots differ in size');
  let d = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    d += Math.abs(a.data[i] - b.data[i]) + Math.abs(a.data[i + 1] - b.data[i + 1]) + Math.abs(a.data[i + 2] - b.data[i + 2]);
  }
  return d / ((a.data.length / 4) * 3);
}

/** Waits until the preview rendered at least `after + 1` frames and the compositor showed it. */
async function waitFrame(page, after) {
  await page.waitForFunction((n) => window.__swatch.frames > n, after, { timeout: 15_000 });
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

async function main() {
  const opt = parseArgs(process.argv.slice(2));
  if (!statSync(opt.photo, { throwIfNoEntry: false })?.isFile()) usage(`no photo at ${opt.photo}`);
  if (!statSync(join(DIST, 'index.html'), { throwIfNoEntry: false })) usage('web/dist is not built (scripts/build_web.sh)');
  mkdirSync(opt.out, { recursive: true });
  const watchdog = setTimeout(() => {
    console.error('browser test: gave up (overall time limit)');
    process.exit(1);
  }, opt.timeoutMs + 240_000);

  const server = await serveDist(opt.webPort);
  const profile = mkdtempSync(join(tmpdir(), 'swatch-chromium-'));
  const pageErrors = [];
  let context;
  let page;
  try {
    context = await step('launch Chromium', 60_000, () =>
      chromium.launchPersistentContext(profile, {
        executablePath: opt.chromium,
        args: CHROMIUM_ARGS,
        headless: true,
        acceptDownloads: true,
        viewport: { width: 412, height: 915 }, // a phone's width
      }),
    );
    page = context.pages()[0] ?? (await context.newPage());
    page.on('pageerror', (e) => pageErrors.push(e.message));
    page.on('console', (m) => m.type() === 'error' && pageErrors.push(m.text()));

    const appUrl = `http://127.0.0.1:${opt.webPort}/?api=${encodeURIComponent(opt.api)}`;
    await step('open the app', 30_000, async () => {
      await page.goto(appUrl, { waitUntil: 'load', timeout: 30_000 });
      await page.waitForFunction(() => window.__swatch !== undefined, null, { timeout: 10_000 });
    });

    await step('load the catalogue with the key', 30_000, async () => {
      await page.fill('#api-key', opt.key);
      await page.press('#api-key', 'Tab'); // `change`: the app loads the catalogue
      await page.waitForFunction(
        () => document.querySelectorAll('#material-class option').length > 0 || window.__swatch.lastError || document.querySelector('#status.error'),
        null,
        { timeout: 25_000 },
      );
      const error = await page.$eval('#status', (e) => (e.classList.contains('error') ? e.textContent : ''));
      if (error) throw new Failure(error);
    });

    await step('fill the form', 15_000, async () => {
      await page.setInputFiles('#photo-file', opt.photo);
      await page.selectOption('#material-class', opt.materialClass);
      await page.fill('#resolution', opt.resolution);
      await page.fill('#iterations', opt.iterations);
    });

    await page.click('#submit');
    const done = await step('run the capture', opt.timeoutMs, () =>
      waitHook(page, (h) => ['succeeded', 'failed', 'cancelled'].includes(h.state), opt.timeoutMs),
    );
    if (done.state !== 'succeeded') throw new Failure(`the capture ended ${done.state}: ${done.status}`);
    if (done.progressEvents < 1) throw new Failure('no progress update was shown before the capture ended');
    const shownUpdates = Number(await page.getAttribute('#progress', 'data-updates'));
    if (shownUpdates !== done.progressEvents) throw new Failure(`the page shows ${shownUpdates} updates, the hook ${done.progressEvents}`);

    const ready = await step('show the 3D preview', 60_000, () => waitHook(page, (h) => h.previewReady, 60_000));
    const canvas = page.locator('#preview canvas');
    await waitFrame(page, 0);
    const shot1 = await step('screenshot the preview', 30_000, () => canvas.screenshot({ path: join(opt.out, 'preview-1.png') }));
    const first = pixels(shot1);
    const blankVariance = variance(first);
    if (!(blankVariance > MIN_VARIANCE)) {
      throw new Failure(`the 3D preview looks blank (luminance variance ${blankVariance.toFixed(2)} <= ${MIN_VARIANCE})`);
    }

    const frames = await page.evaluate(() => window.__swatch.frames);
    await step('move the light', 20_000, async () => {
      await page.fill('#light-azimuth', '225');
      await page.fill('#light-elevation', '15');
      await waitFrame(page, frames);
    });
    const second = pixels(await canvas.screenshot({ path: join(opt.out, 'preview-2.png') }));
    const lightChange = meanDifference(first, second);
    if (!(lightChange > MIN_LIGHT_CHANGE)) {
      throw new Failure(`moving the light barely changed the preview (mean difference ${lightChange.toFixed(2)} <= ${MIN_LIGHT_CHANGE})`);
    }
    await page.screenshot({ path: join(opt.out, 'page.png'), fullPage: true });

    const glbPath = join(opt.out, 'material.glb');
    await page.selectOption('#export-size', '512'); // quicker to make than the default 1024
    const glbSigned = (await page.getAttribute('#export-glb', 'data-signed')) === 'true';
    await step('download the GLB export', 120_000, async () => {
      const download = page.waitForEvent('download', { timeout: 110_000 });
      const shownError = page
        .waitForSelector('#status.error', { timeout: 110_000 })
        .then(async (el) => {
          throw new Failure(`the app shows an error: ${await el.textContent()}`);
        });
      // A signed link is followed by the browser itself: an error answer would replace the page.
      const refused = page
        .waitForResponse((r) => new URL(r.url()).pathname.endsWith('/export') && r.status() >= 400, { timeout: 110_000 })
        .then(async (r) => {
          const body = await r.text().catch(() => '');
          let detail = body.slice(0, 300);
          try {
            detail = JSON.parse(body).detail ?? detail;
          } catch {}
          throw new Failure(`the server answered ${r.status()} to ${new URL(r.url()).pathname}: ${detail}`);
        });
      await page.click('#export-glb');
      const d = await Promise.race([download, shownError, refused]);
      shownError.catch(() => {});
      refused.catch(() => {});
      const failure = await d.failure();
      if (failure) throw new Failure(`the download failed: ${failure}`);
      await d.saveAs(glbPath);
    });
    const glb = readFileSync(glbPath);
    if (glb.length < 12 || glb.readUInt32LE(0) !== 0x46546c67) {
      throw new Failure(`material.glb is not a GLB (${glb.length} bytes, starts ${JSON.stringify(glb.subarray(0, 16).toString('latin1'))})`);
    }
    const report = await step('validate the GLB', 60_000, () =>
      validator.validateBytes(new Uint8Array(glb), {
        uri: 'material.glb',
        maxIssues: 100,
        externalResourceFunction: (uri) => Promise.reject(new Error(`external resource ${uri} (a GLB should hold everything)`)),
      }),
    );
    const errors = report.issues.numErrors;
    if (errors !== 0) {
      const list = report.issues.messages.filter((m) => m.severity === 0).slice(0, 5).map((m) => `${m.code} ${m.pointer ?? ''}: ${m.message}`);
      throw new Failure(`the glTF validator found ${errors} error(s): ${list.join('; ')}`);
    }
    if (pageErrors.length) console.error(`browser test: page console errors (not fatal): ${pageErrors.join(' | ')}`);

    console.log(
      JSON.stringify({
        ok: true,
        progress_events: done.progressEvents,
        progress_transport: done.transport,
        blank_variance: Number(blankVariance.toFixed(2)),
        light_change: Number(lightChange.toFixed(2)),
        glb_bytes: glb.length,
        gltf_errors: errors,
        gltf_warnings: report.issues.numWarnings,
        signed_urls_used: Boolean(ready.signedUrlsUsed && glbSigned && done.transport === 'events'),
        signed_urls: { events: done.transport === 'events', maps: Boolean(ready.signedUrlsUsed), exports: glbSigned },
        screenshots: ['preview-1.png', 'preview-2.png', 'page.png'].map((f) => join(opt.out, f)),
      }),
    );
  } catch (e) {
    const message = e instanceof Error ? e.message : String(e);
    if (page) await page.screenshot({ path: join(opt.out, 'failure.png'), fullPage: true }).catch(() => {});
    console.error(`browser test failed: ${message}`);
    if (pageErrors.length) console.error(`page errors: ${pageErrors.join(' | ')}`);
    console.log(JSON.stringify({ ok: false, error: message }));
    process.exitCode = 1;
  } finally {
    clearTimeout(watchdog);
    await context?.close().catch(() => {});
    server.close();
    rmSync(profile, { recursive: true, force: true });
  }
}

await main();
