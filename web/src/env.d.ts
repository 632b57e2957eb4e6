/// <reference types="vite/client" />

/** A bounded integer option of the contract (CaptureOptions), injected at build time. */
interface Bounds {
  min: number;
  max: number;
  step: number;
  default: number;
}

/** The capture options' bounds and defaults, read from openapi.yaml by vite.config.js. */
declare const __CAPTURE_LIMITS__: {
  resolution: Bounds;
  iterations: Bounds;
  seed: Bounds;
};
