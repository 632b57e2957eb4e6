// The 3D preview: a subdivided plane tiled 2×2 with the material (albedo in sRGB, roughness,
// OpenGL normal map, displacement from height), orbit controls, and a directional light the
// user moves (azimuth, elevation, intensity). Renders on demand, not in a loop.

import {
  Color,
  DirectionalLight,
  HemisphereLight,
  Mesh,
  MeshBasicMaterial,
  MeshStandardMaterial,
  NoColorSpace,
  PerspectiveCamera,
  PlaneGeometry,
  RepeatWrapping,
  SRGBColorSpace,
  Scene,
  SphereGeometry,
  type Texture,
  TextureLoader,
  WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import type { MapUrls } from './maps-view';

/** Repeats of the material across the plane. */
const TILES = 2;
/** Quads per side of the plane (for the displacement). */
const SEGMENTS = 256;
/** Distance of the light from the centre (its direction is what matters). */
const LIGHT_DISTANCE = 3;

export interface Light {
  azimuth: number;
  elevation: number;
  intensity: number;
}

export class Preview {
  /** Frames rendered (the browser test reads it). */
  frames = 0;
  private readonly container: HTMLElement;
  private readonly renderer: WebGLRenderer;
  private readonly scene = new Scene();
  private readonly camera = new PerspectiveCamera(40, 4 / 3, 0.05, 50);
  private readonly controls: OrbitControls;
  private readonly light = new DirectionalLight(0xffffff, 3);
  private readonly marker = new Mesh(new SphereGeometry(0.05, 16, 8), new MeshBasicMaterial({ color: 0xffee88 }));
  private readonly material = new MeshStandardMaterial({ color: 0xffffff, metalness: 0 });
  private textures: Texture[] = [];
  private pending = false;

  /** Throws when the browser has no WebGL. */
  constructor(container: HTMLElement) {
    this.container = container;
    this.renderer = new WebGLRenderer({ antialias: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.renderer.domElement.setAttribute('aria-label', 'Material preview');
    this.renderer.domElement.setAttribute('role', 'img');
    container.append(this.renderer.domElement);

    this.scene.background = new Color(0x1d1f24);
    const plane = new Mesh(new PlaneGeometry(2, 2, SEGMENTS, SEGMENTS), this.material);
    plane.rotation.x = -Math.PI / 2;
    this.scene.add(plane, this.light, this.light.target, this.marker, new HemisphereLight(0xffffff, 0x202020, 0.25));

    this.camera.position.set(0, 1.75, 2.15);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.set(0, 0, 0);
    this.controls.minDistance = 0.6;
    this.controls.maxDistance = 6;
    this.controls.maxPolarAngle = Math.PI / 2 - 0.05;
    this.controls.addEventListener('change', () => this.requestRender());
    this.controls.update();

    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  /** Loads the maps as textures and shows them. */
  async show(urls: MapUrls): Promise<void> {
    const loader = new TextureLoader();
    const [albedo, roughness, normal, height] = await Promise.all(
      [urls.albedo, urls.roughness, urls.normal, urls.height].map((u) => loader.loadAsync(u)),
    );
    if (!albedo || !roughness || !normal || !height) throw new Error('a map did not load');
    for (const t of this.textures) t.dispose();
    this.textures = [albedo, roughness, normal, height];
    for (const t of this.textures) {
      t.wrapS = t.wrapT = RepeatWrapping;
      t.repeat.set(TILES, TILES);
      t.anisotropy = this.renderer.capabilities.getMaxAnisotropy();
      t.colorSpace = NoColorSpace;
    }
    albedo.colorSpace = SRGBColorSpace;
    Object.assign(this.material, {
      map: albedo,
      roughnessMap: roughness,
      roughness: 1,
      normalMap: normal,
      displacementMap: height,
    });
    this.material.needsUpdate = true;
    this.renderNow();
  }

  setLight({ azimuth, elevation, intensity }: Light): void {
    const az = (azimuth * Math.PI) / 180;
    const el = (elevation * Math.PI) / 180;
    this.light.position.set(
      LIGHT_DISTANCE * Math.cos(el) * Math.cos(az),
      LIGHT_DISTANCE * Math.sin(el),
      LIGHT_DISTANCE * Math.cos(el) * Math.sin(az),
    );
    this.light.intensity = intensity;
    this.marker.position.copy(this.light.position).multiplyScalar(0.45);
    this.requestRender();
  }

  /** Displacement from the height map, in plane units (the plane is 2 wide). */
  setRelief(scale: number): void {
    this.material.displacementScale = scale;
    this.material.displacementBias = -scale / 2;
    this.requestRender();
  }

  /** The canvas. */
  get canvas(): HTMLCanvasElement {
    return this.renderer.domElement;
  }

  private resize(): void {
    const width = Math.max(1, this.container.clientWidth);
    const height = Math.max(1, Math.round((width * 3) / 4));
    this.renderer.setSize(width, height);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.renderNow();
  }

  private requestRender(): void {
    if (this.pending) return;
    this.pending = true;
    requestAnimationFrame(() => this.renderNow());
  }

  private renderNow(): void {
    this.pending = false;
    this.renderer.render(this.scene, this.camera);
    this.frames++;
    this.container.dataset.frames = String(this.frames);
  }
}
