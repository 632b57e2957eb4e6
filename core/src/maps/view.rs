//! The exported images of a material's [`MapPlanes`], pixel by pixel: the four maps as they
//! are written (height flipped with H, albedo in sRGB or linear, normals in a convention) and
//! the flash re-render, each encoded straight from the planes as a stream of rows, so that an
//! 8192² map costs its planes and a few rows (issue 46, item 5).

use std::io::{Seek, Write};

use super::planes::MapPlanes;
use super::request::Target;
use super::set::{MapFormat, MapKind};
use crate::Material;
use crate::export::{self, Depth, ExportError};
use crate::render::{
    Flash, NormalConvention, export_normal_scale, normal_from_differences, slope_scale,
};

/// The files a material's full set of maps is written as (`swatch render`, `swatch capture`):
/// name, image and format.
pub const MAP_FILES: [(&str, Target, MapFormat); 6] = [
    ("albedo.png", Target::Map(MapKind::Albedo), MapFormat::Png),
    ("height.png", Target::Map(MapKind::Height), MapFormat::Png16),
    ("height.exr", Target::Map(MapKind::Height), MapFormat::Exr),
    (
        "roughness.png",
        Target::Map(MapKind::Roughness),
        MapFormat::Png,
    ),
    ("normal.png", Target::Map(MapKind::Normal), MapFormat::Png),
    ("render.png", Target::Render, MapFormat::Png),
];

/// A material's planes, read as exported images.
pub struct MapView<'a> {
    material: &'a Material,
    planes: &'a MapPlanes,
}

/// Plane indices of the maps.
const HEIGHT: usize = 0;
const ALBEDO: usize = 1;
const ROUGHNESS: usize = 4;

impl<'a> MapView<'a> {
    /// The images of `planes`, which are `material`'s maps.
    pub fn new(material: &'a Material, planes: &'a MapPlanes) -> Self {
        Self { material, planes }
    }

    /// Side in pixels.
    pub fn size(&self) -> usize {
        self.planes.size()
    }

    /// Values per pixel of `target`: 1 for height and roughness, 3 otherwise.
    pub fn channels(target: Target) -> usize {
        match target {
            Target::Map(MapKind::Height | MapKind::Roughness) => 1,
            _ => 3,
        }
    }

    /// Row `y` of `target` (`channels × size`, interleaved): height as exported (`1 − h` when
    /// H < 0), albedo linear, or sRGB-encoded when `srgb`, roughness, unit normals encoded in
    /// [0, 1] in `normals`' convention (or raw vectors when `raw_normals`), the re-render.
    fn row(&self, target: Target, style: Style, y: usize, out: &mut [f32]) {
        let s = self.size();
        let below = (y + 1) % s.max(1);
        let mut h = vec![0f32; s];
        let mut hb = vec![0f32; s];
        let flip = self.material.height_scale < 0.0;
        let exported = |v: f32| if flip { 1.0 - v } else { v };
        match target {
            Target::Map(MapKind::Height) => {
                self.planes.row(HEIGHT, y, out);
                out.iter_mut().for_each(|v| *v = exported(*v));
            }
            Target::Map(MapKind::Roughness) => self.planes.row(ROUGHNESS, y, out),
            Target::Map(MapKind::Albedo) => {
                for c in 0..3 {
                    self.planes.row(ALBEDO + c, y, &mut h);
                    for (px, &v) in out.chunks_mut(3).zip(&h) {
                        px[c] = if style.srgb {
                            export::srgb_encode(v)
                        } else {
                            v
                        };
                    }
                }
            }
            Target::Map(MapKind::Normal) => {
                self.planes.row(HEIGHT, y, &mut h);
                self.planes.row(HEIGHT, below, &mut hb);
                // The exported height's normals at the exported scale |H| (`MapSet::new`).
                let k = slope_scale(s, export_normal_scale(self.material.height_scale));
                for (x, px) in out.chunks_mut(3).enumerate() {
                    let e = exported(h[x]);
                    let (dx, dy) = (exported(h[(x + 1) % s]) - e, exported(hb[x]) - e);
                    let n = normal_from_differences(dx, dy, k);
                    let green = if style.normals == NormalConvention::DirectX {
                        -n[1]
                    } else {
                        n[1]
                    };
                    let n = [n[0], green, n[2]];
                    for (p, v) in px.iter_mut().zip(n) {
                        *p = if style.raw_normals {
                            v
                        } else {
                            ((v + 1.0) * 0.5).clamp(0.0, 1.0)
                        };
                    }
                }
            }
            Target::Render => {
                let m = self.material;
                let flash = Flash::new(s, m.height_scale, m.light_scale, m.specular);
                self.planes.row(HEIGHT, y, &mut h);
                self.planes.row(HEIGHT, below, &mut hb);
                let mut a = [vec![0f32; s], vec![0f32; s], vec![0f32; s]];
                for (c, plane) in a.iter_mut().enumerate() {
                    self.planes.row(ALBEDO + c, y, plane);
                }
                let mut rough = vec![0f32; s];
                self.planes.row(ROUGHNESS, y, &mut rough);
                for (x, px) in out.chunks_mut(3).enumerate() {
                    let (dx, dy) = (h[(x + 1) % s] - h[x], hb[x] - h[x]);
                    let v = flash.pixel(y, x, dx, dy, [a[0][x], a[1][x], a[2][x]], rough[x]);
                    px.copy_from_slice(&v);
                }
            }
        }
    }

    /// Writes `target` as `format` to `out`, row by row (albedo and the re-render's PNGs in
    /// sRGB, the re-render being display-referred already; EXRs linear, normals as vectors).
    pub fn write<W: Write + Seek>(
        &self,
        target: Target,
        format: MapFormat,
        normals: NormalConvention,
        out: W,
    ) -> Result<(), ExportError> {
        let s = self.size();
        let ch = Self::channels(target);
        let exr = format == MapFormat::Exr;
        let style = Style {
            srgb: !exr,
            raw_normals: exr,
            normals,
        };
        match format {
            MapFormat::Png | MapFormat::Png16 => {
                let depth = if format == MapFormat::Png {
                    Depth::Eight
                } else {
                    Depth::Sixteen
                };
                export::write_png(out, s, s, ch, depth, |y, buf| {
                    self.row(target, style, y, buf)
                })
            }
            MapFormat::Exr => {
                // EXR asks pixel by pixel, a scan line at a time: keep the line it is on.
                let line = std::sync::Mutex::new((usize::MAX, vec![0f32; ch * s]));
                export::write_exr(out, s, s, ch, |y, x| {
                    let mut guard = line.lock().unwrap_or_else(|e| e.into_inner());
                    let (at, buf) = &mut *guard;
                    if *at != y {
                        self.row(target, style, y, buf);
                        *at = y;
                    }
                    let mut v = [0f32; 3];
                    v[..ch].copy_from_slice(&buf[x * ch..(x + 1) * ch]);
                    if ch == 1 {
                        v = [v[0]; 3];
                    }
                    v
                })
            }
        }
    }

    /// [`MapView::write`] into memory.
    pub fn encode(
        &self,
        target: Target,
        format: MapFormat,
        normals: NormalConvention,
    ) -> Result<Vec<u8>, ExportError> {
        let mut out = std::io::Cursor::new(Vec::new());
        self.write(target, format, normals, &mut out)?;
        Ok(out.into_inner())
    }
}

/// Why a map file could not be written.
#[derive(Debug, thiserror::Error)]
#[error("writing {path}: {source}")]
pub struct WriteFileError {
    /// The file.
    pub path: std::path::PathBuf,
    /// What failed.
    #[source]
    pub source: ExportError,
}

impl MapView<'_> {
    /// Writes [`MAP_FILES`] into `dir`, all at once (each file's compression is serial, its
    /// rows are made in parallel), each streamed from the planes; the bytes written.
    pub fn write_files(
        &self,
        dir: &std::path::Path,
        normals: NormalConvention,
    ) -> Result<u64, WriteFileError> {
        std::thread::scope(|scope| {
            let writers: Vec<_> = MAP_FILES
                .iter()
                .map(|&(name, target, format)| {
                    let path = dir.join(name);
                    scope.spawn(move || {
                        let written = (|| -> Result<u64, ExportError> {
                            let mut out = std::io::BufWriter::new(std::fs::File::create(&path)?);
                            self.write(target, format, normals, &mut out)?;
                            out.flush()?;
                            Ok(out.get_ref().metadata()?.len())
                        })();
                        written.map_err(|source| WriteFileError { path, source })
                    })
                })
                .collect();
            writers.into_iter().try_fold(0, |sum, w| {
                let written = w.join().unwrap_or_else(|_| {
                    Err(WriteFileError {
                        path: dir.to_path_buf(),
                        source: ExportError::Shape("a map writer panicked".into()),
                    })
                })?;
                Ok(sum + written)
            })
        })
    }
}

/// How the maps are written in one format.
#[derive(Clone, Copy)]
struct Style {
    /// Albedo sRGB-encoded (PNG) rather than linear (EXR).
    srgb: bool,
    /// Normals as raw vectors (EXR) rather than encoded in [0, 1] (PNG).
    raw_normals: bool,
    normals: NormalConvention,
}
