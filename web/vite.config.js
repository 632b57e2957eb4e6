// Vite build of the Swatch web client: two pages (the app and the API reference), fixed output
// names (the server embeds dist/ and CI checks it is current, so no content hashes), one script
// chunk, no source maps: the same input gives byte-identical output.
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';
import { parse } from 'yaml';

const require = createRequire(import.meta.url);
// The contract; SWATCH_OPENAPI points elsewhere (a draft) while developing.
const spec = process.env.SWATCH_OPENAPI || fileURLToPath(new URL('../openapi.yaml', import.meta.url));
const redoc = require.resolve('redoc/bundles/redoc.standalone.js');

/** The capture option bounds and defaults, read from the contract (CaptureOptions). */
function captureLimits() {
  const props = parse(readFileSync(spec, 'utf8')).components.schemas.CaptureOptions.properties;
  const bounds = (p) => ({
    min: p.minimum,
    max: p.maximum,
    step: p.multipleOf ?? 1,
    default: p.default,
  });
  return {
    resolution: bounds(props.resolution),
    iterations: bounds(props.iterations),
    seed: bounds(props.seed),
  };
}

/** The one thing the viewer loads from elsewhere: its sidebar logo (it hides it on error). */
const REDOC_CDN_LOGO = '"https://cdn.redoc.ly/redoc/logo-mini.svg"';

/** The API reference viewer (already a minified standalone bundle), minus its CDN logo. */
const redocFiles = {
  'assets/redoc.standalone.js': () => {
    const js = readFileSync(redoc, 'utf8');
    if (!js.includes(REDOC_CDN_LOGO)) console.warn('vite.config.js: the Redoc logo URL moved; check docs.html loads nothing from a CDN');
    return js.replaceAll(REDOC_CDN_LOGO, '"data:,"');
  },
  'assets/redoc.standalone.js.LICENSE.txt': () => readFileSync(`${redoc}.LICENSE.txt`),
};

/** Emits the viewer into the build; in `vite dev`, serves it and the spec. */
function apiReference() {
  return {
    name: 'swatch-api-reference',
    generateBundle() {
      for (const [fileName, read] of Object.entries(redocFiles)) {
        this.emitFile({ type: 'asset', fileName, source: read() });
      }
    },
    configureServer(server) {
      const files = { ...redocFiles, 'openapi.yaml': () => readFileSync(spec) };
      server.middlewares.use((req, res, next) => {
        const path = (req.url ?? '').split('?')[0].slice(1);
        const read = files[path];
        if (!read) return next();
        res.setHeader('Content-Type', path.endsWith('.yaml') ? 'application/yaml' : 'text/javascript');
        res.end(read());
      });
    },
  };
}

export default defineConfig({
  // Root-relative URLs: the pages work at `/`, `/docs` and from any static server's root.
  base: '/',
  define: {
    __CAPTURE_LIMITS__: JSON.stringify(captureLimits()),
  },
  plugins: [apiReference()],
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    sourcemap: false,
    modulePreload: { polyfill: false },
    reportCompressedSize: true,
    chunkSizeWarningLimit: 1024,
    rollupOptions: {
      input: {
        index: fileURLToPath(new URL('index.html', import.meta.url)),
        docs: fileURLToPath(new URL('docs.html', import.meta.url)),
      },
      output: {
        // The app is one chunk (no dynamic imports); docs.html has no script of its own.
        entryFileNames: (chunk) => (chunk.name === 'index' ? 'assets/app.js' : 'assets/[name].js'),
        assetFileNames: 'assets/[name][extname]',
      },
    },
  },
});
