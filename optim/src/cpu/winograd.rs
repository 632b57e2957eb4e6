//! Winograd minimal filtering for 3×3 convolutions, stride 1, zero padding 1.
//!
//! F(m×m, 3×3) computes an m×m output tile from an α×α input tile (α = m + 2) as
//! `Y = Aᵀ [(G g Gᵀ) ⊙ (Bᵀ d B)] A`. Summed over input channels, the element-wise product
//! becomes α² independent matrix products `M_ξ = U_ξ · V_ξ` (K×C times C×P for P tiles), so a
//! layer costs α²·K·C·P multiplications instead of 9·m²·K·C·P: 2.25× fewer for F(2×2, 3×3),
//! 4× fewer for F(4×4, 3×3).
//!
//! The filters `U = G g Gᵀ` of a frozen network are transformed once ([`Filters::forward`],
//! [`Filters::input_gradient`]). The input gradient of a 3×3 convolution with padding 1 is
//! itself such a convolution, with each filter rotated by 180° and the roles of input and
//! output channels swapped, so the same code serves both directions.
//!
//! Work is split into cache-sized chunks of tile rows. When there are enough of them, each
//! chunk is a rayon job that runs transform → products → inverse transform alone, on buffers
//! leased from a pool; small layers instead run each of the three phases in parallel (over
//! channels, over the α² products, over output channels). The split depends only on the layer
//! shape, never on the thread count or on scheduling, so results are bit-for-bit reproducible.

// The tile kernels index small constant-size arrays by position on purpose: the loops unroll
// and the indices make the transforms readable.
#![allow(clippy::needless_range_loop)]

use std::sync::Mutex;

use rayon::prelude::*;
use swatch_core::Real;

use super::matmul::{Layout, SendPtr, matmul, matmul_raw};

/// Which Winograd tile a convolution uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum WinogradKind {
    /// F(2×2, 3×3): 4×4 input tiles, 16 products, 2.25× fewer multiplications.
    F2,
    /// F(4×4, 3×3): 6×6 input tiles, 36 products, 4× fewer multiplications.
    F4,
}

impl WinogradKind {
    /// Output tile side m.
    pub fn m(self) -> usize {
        match self {
            Self::F2 => 2,
            Self::F4 => 4,
        }
    }

    /// Input tile side α = m + 2.
    pub fn alpha(self) -> usize {
        self.m() + 2
    }

    /// Multiplications per output pixel, per input and output channel pair (direct: 9).
    pub fn mults_per_output(self) -> f64 {
        let a = self.alpha() as f64;
        let m = self.m() as f64;
        a * a / (m * m)
    }
}

/// The constants and the 1-D transforms of one tile size.
trait Tile: Send + Sync + 'static {
    /// Output tile side.
    const M: usize;
    /// Input tile side.
    const A: usize;
    /// `G`, α×3, row-major.
    const G: &'static [f64];
    /// `Bᵀ` applied to one line of α inputs (only the first α entries are used).
    fn input_1d<T: Real>(d: [T; 6]) -> [T; 6];
    /// `Aᵀ` applied to one line of α transformed values, giving m outputs.
    fn output_1d<T: Real>(v: [T; 6]) -> [T; 4];
}

/// F(2×2, 3×3) with the interpolation points 0, ±1, ∞.
struct F2;
/// F(4×4, 3×3) with the interpolation points 0, ±1, ±2, ∞.
struct F4;

impl Tile for F2 {
    const M: usize = 2;
    const A: usize = 4;
    const G: &'static [f64] = &[1.0, 0.0, 0.0, 0.5, 0.5, 0.5, 0.5, -0.5, 0.5, 0.0, 0.0, 1.0];

    #[inline(always)]
    fn input_1d<T: Real>(d: [T; 6]) -> [T; 6] {
        let z = T::zero();
        [d[0] - d[2], d[1] + d[2], d[2] - d[1], d[1] - d[3], z, z]
    }

    #[inline(always)]
    fn output_1d<T: Real>(v: [T; 6]) -> [T; 4] {
        let z = T::zero();
        [v[0] + v[1] + v[2], v[1] - v[2] - v[3], z, z]
    }
}

impl Tile for F4 {
    const M: usize = 4;
    const A: usize = 6;
    const G: &'static [f64] = &[
        1.0 / 4.0,
        0.0,
        0.0,
        -1.0 / 6.0,
        -1.0 / 6.0,
        -1.0 / 6.0,
        -1.0 / 6.0,
        1.0 / 6.0,
        -1.0 / 6.0,
        1.0 / 24.0,
        1.0 / 12.0,
        1.0 / 6.0,
        1.0 / 24.0,
        -1.0 / 12.0,
        1.0 / 6.0,
        0.0,
        0.0,
        1.0,
    ];

    #[inline(always)]
    fn input_1d<T: Real>(d: [T; 6]) -> [T; 6] {
        let two = T::c(2.0);
        let four = T::c(4.0);
        let five = T::c(5.0);
        let p = d[4] - four * d[2];
        let q = d[3] - four * d[1];
        let r = d[4] - d[2];
        let s = two * (d[3] - d[1]);
        [
            four * d[0] - five * d[2] + d[4],
            p + q,
            p - q,
            r + s,
            r - s,
            four * d[1] - five * d[3] + d[5],
        ]
    }

    #[inline(always)]
    fn output_1d<T: Real>(v: [T; 6]) -> [T; 4] {
        let two = T::c(2.0);
        let four = T::c(4.0);
        let eight = T::c(8.0);
        let a = v[1] + v[2];
        let b = v[1] - v[2];
        let c = v[3] + v[4];
        let d = v[3] - v[4];
        [
            v[0] + a + c,
            b + two * d,
            a + four * c,
            b + eight * d + v[5],
        ]
    }
}

/// Transformed filters `U_ξ` of one convolution, ready for the tile products.
#[derive(Clone, Debug)]
pub struct Filters<T> {
    kind: WinogradKind,
    cout: usize,
    cin: usize,
    /// `α² × cout × cin`, row-major: `u[ξ][o][i]`.
    u: Vec<T>,
}

impl<T: Real> Filters<T> {
    /// Transforms the filters `weight` (`[cout][cin][3][3]`) of a forward convolution.
    pub fn forward(kind: WinogradKind, weight: &[T], cout: usize, cin: usize) -> Self {
        assert_eq!(
            weight.len(),
            cout * cin * 9,
            "filter bank size does not match its shape"
        );
        Self::build(kind, cout, cin, |o, i, rs| weight[(o * cin + i) * 9 + rs])
    }

    /// Transforms the filters of the convolution that maps an output gradient of the forward
    /// convolution `weight` (`[cout][cin][3][3]`) to its input gradient: each 3×3 filter is
    /// rotated by 180° and input and output channels trade places.
    pub fn input_gradient(kind: WinogradKind, weight: &[T], cout: usize, cin: usize) -> Self {
        assert_eq!(
            weight.len(),
            cout * cin * 9,
            "filter bank size does not match its shape"
        );
        Self::build(kind, cin, cout, |o, i, rs| {
            weight[(i * cin + o) * 9 + 8 - rs]
        })
    }

    /// `U_ξ[o][i] = Σ_{r,s} G[x][r] · G[y][s] · g(o, i, 3r + s)` for ξ = (x, y), in f64.
    fn build(
        kind: WinogradKind,
        cout: usize,
        cin: usize,
        g: impl Fn(usize, usize, usize) -> T + Sync,
    ) -> Self {
        let gm = match kind {
            WinogradKind::F2 => F2::G,
            WinogradKind::F4 => F4::G,
        };
        let a = kind.alpha();
        // Filters regrouped as wt[o][rs][i] so the inner loop runs over contiguous i.
        let mut wt = vec![0.0f64; cout * 9 * cin];
        wt.par_chunks_mut(9 * cin.max(1))
            .enumerate()
            .for_each(|(o, blk)| {
                for rs in 0..9 {
                    for i in 0..cin {
                        blk[rs * cin + i] = g(o, i, rs).f64();
                    }
                }
            });
        let mut u = vec![T::zero(); a * a * cout * cin];
        let n = (cout * cin).max(1);
        u.par_chunks_mut(n).enumerate().for_each(|(xi, ub)| {
            let (x, y) = (xi / a, xi % a);
            let mut coef = [0.0f64; 9];
            for (rs, c) in coef.iter_mut().enumerate() {
                *c = gm[x * 3 + rs / 3] * gm[y * 3 + rs % 3];
            }
            let mut acc = vec![0.0f64; cin];
            for o in 0..cout {
                acc.fill(0.0);
                for (rs, c) in coef.iter().enumerate() {
                    if *c != 0.0 {
                        let src = &wt[(o * 9 + rs) * cin..(o * 9 + rs + 1) * cin];
                        acc.iter_mut().zip(src).for_each(|(a, s)| *a += c * s);
                    }
                }
                ub[o * cin..(o + 1) * cin]
                    .iter_mut()
                    .zip(&acc)
                    .for_each(|(d, s)| *d = T::c(*s));
            }
        });
        Self { kind, cout, cin, u }
    }

    /// The tile kind these filters were transformed for.
    pub fn kind(&self) -> WinogradKind {
        self.kind
    }

    /// Output channels of the convolution these filters implement.
    pub fn cout(&self) -> usize {
        self.cout
    }

    /// Input channels of the convolution these filters implement.
    pub fn cin(&self) -> usize {
        self.cin
    }
}

/// What happens to each output value after the inverse transform.
#[derive(Clone, Copy, Debug)]
pub enum Epilogue<'a, T> {
    /// Store the convolution as is.
    Plain,
    /// Add a per-channel bias.
    Bias(&'a [T]),
    /// Add a per-channel bias, then apply ReLU.
    BiasRelu(&'a [T]),
    /// Multiply by the ReLU derivative `[a > 0]` of the activation `a` (same shape as the
    /// output): the backward of a ReLU that preceded the convolution.
    ReluMask(&'a [T]),
}

/// The epilogue of one output channel, restricted to that channel.
#[derive(Clone, Copy)]
enum ChanEpi<'a, T> {
    Plain,
    Bias(T),
    BiasRelu(T),
    Mask(&'a [T]),
}

/// Reusable buffers for [`conv`]; keep one per network evaluation to avoid reallocating.
#[derive(Debug)]
pub struct Scratch<T> {
    /// Buffers of idle chunk workers; a worker leases one and returns it when done.
    pool: Mutex<Vec<TaskBufs<T>>>,
    /// Tiles per chunk (tuning knob, see [`Scratch::set_chunk_tiles`]).
    chunk_tiles: Option<usize>,
}

/// A [`TaskBufs`] taken from a [`Scratch`] pool, given back on drop.
struct Lease<'a, T> {
    bufs: TaskBufs<T>,
    pool: &'a Mutex<Vec<TaskBufs<T>>>,
}

impl<'a, T> Lease<'a, T> {
    fn take(pool: &'a Mutex<Vec<TaskBufs<T>>>) -> Self {
        let bufs = pool
            .lock()
            .ok()
            .and_then(|mut p| p.pop())
            .unwrap_or_else(TaskBufs::new);
        Self { bufs, pool }
    }
}

impl<T> Drop for Lease<'_, T> {
    fn drop(&mut self) {
        if let Ok(mut p) = self.pool.lock() {
            p.push(std::mem::replace(&mut self.bufs, TaskBufs::new()));
        }
    }
}

#[derive(Debug)]
struct TaskBufs<T> {
    v: Vec<T>,
    m: Vec<T>,
    ph: Vec<T>,
    orow: Vec<T>,
}

impl<T> TaskBufs<T> {
    fn new() -> Self {
        Self {
            v: Vec::new(),
            m: Vec::new(),
            ph: Vec::new(),
            orow: Vec::new(),
        }
    }
}

impl<T: Real> Default for Scratch<T> {
    fn default() -> Self {
        Self::new()
    }
}

impl<T: Real> Scratch<T> {
    /// Empty buffers; they grow on first use.
    pub fn new() -> Self {
        Self {
            pool: Mutex::new(Vec::new()),
            chunk_tiles: None,
        }
    }

    /// Overrides the number of tiles a chunk job transforms at once (default: chosen so the
    /// transformed inputs and products of a chunk stay in the L2 cache).
    pub fn set_chunk_tiles(&mut self, tiles: Option<usize>) {
        self.chunk_tiles = tiles.map(|t| t.max(1));
    }
}

/// Fewest chunks worth scheduling as separate jobs; smaller layers run phase by phase.
const MIN_CHUNKS: usize = 4;

/// Default chunk size: the transformed inputs plus products of a chunk, α²·(C+K)·P values,
/// are kept near 1.5 MB so they stay in a 2 MB L2 cache; never fewer than 64 tiles, so the
/// products stay efficient.
fn default_chunk_tiles<T>(kind: WinogradKind, cin: usize, cout: usize) -> usize {
    let a2 = kind.alpha() * kind.alpha();
    let per_tile = a2 * (cin + cout) * std::mem::size_of::<T>();
    (1_500_000 / per_tile.max(1)).clamp(64, 1024)
}

/// 3×3 convolution, stride 1, zero padding 1, through Winograd tiles.
///
/// `x` is `cin × h × w`, `out` is `cout × h × w` (both channel-major); `epi` says what to do
/// with each output value. Panics if a slice does not match the shapes (a bug in the caller).
pub fn conv<T: Real>(
    x: &[T],
    h: usize,
    w: usize,
    f: &Filters<T>,
    out: &mut [T],
    epi: Epilogue<'_, T>,
    scratch: &mut Scratch<T>,
) {
    assert_eq!(
        x.len(),
        f.cin * h * w,
        "convolution input does not match its shape"
    );
    assert_eq!(
        out.len(),
        f.cout * h * w,
        "convolution output does not match its shape"
    );
    match epi {
        Epilogue::Bias(b) | Epilogue::BiasRelu(b) => assert_eq!(b.len(), f.cout),
        Epilogue::ReluMask(mk) => assert_eq!(mk.len(), out.len()),
        Epilogue::Plain => {}
    }
    if h == 0 || w == 0 || f.cout == 0 {
        return;
    }
    match f.kind {
        WinogradKind::F2 => conv_tiles::<T, F2>(x, h, w, f, out, epi, scratch),
        WinogradKind::F4 => conv_tiles::<T, F4>(x, h, w, f, out, epi, scratch),
    }
}

/// The shape of one convolution call, shared by the chunk workers.
#[derive(Clone, Copy)]
struct Geom {
    h: usize,
    w: usize,
    tw: usize,
    cin: usize,
    cout: usize,
}

fn chan_epi<'a, T: Real>(
    epi: Epilogue<'a, T>,
    k: usize,
    plane: usize,
    y0: usize,
    w: usize,
) -> ChanEpi<'a, T> {
    match epi {
        Epilogue::Plain => ChanEpi::Plain,
        Epilogue::Bias(b) => ChanEpi::Bias(b[k]),
        Epilogue::BiasRelu(b) => ChanEpi::BiasRelu(b[k]),
        Epilogue::ReluMask(mk) => ChanEpi::Mask(&mk[k * plane + y0 * w..(k + 1) * plane]),
    }
}

fn conv_tiles<T: Real, W: Tile>(
    x: &[T],
    h: usize,
    w: usize,
    f: &Filters<T>,
    out: &mut [T],
    epi: Epilogue<'_, T>,
    scratch: &mut Scratch<T>,
) {
    let (m, a2) = (W::M, W::A * W::A);
    let (th, tw) = (h.div_ceil(m), w.div_ceil(m));
    let g = Geom {
        h,
        w,
        tw,
        cin: f.cin,
        cout: f.cout,
    };
    let plane = h * w;
    let chunk_tiles = scratch
        .chunk_tiles
        .unwrap_or_else(|| default_chunk_tiles::<T>(f.kind, f.cin, f.cout));
    let rows_per_chunk = chunk_tiles.div_ceil(tw).max(1);
    let n_chunks = th.div_ceil(rows_per_chunk);

    if n_chunks >= MIN_CHUNKS {
        // Chunk mode: chunks of tile rows are independent jobs for whichever thread is free
        // (a busy core does not hold the others up); each owns its output rows.
        let bounds: Vec<(usize, usize)> = (0..n_chunks)
            .map(|i| (i * rows_per_chunk, ((i + 1) * rows_per_chunk).min(th)))
            .collect();
        let mut pieces: Vec<Vec<&mut [T]>> =
            (0..n_chunks).map(|_| Vec::with_capacity(f.cout)).collect();
        for pl in out.chunks_mut(plane) {
            let mut rest = pl;
            for (b, &(t0, t1)) in bounds.iter().enumerate() {
                let rows = (t1 * m).min(h) - t0 * m;
                let (head, tail) = rest.split_at_mut(rows * w);
                pieces[b].push(head);
                rest = tail;
            }
        }
        let pool = &scratch.pool;
        pieces
            .into_par_iter()
            .zip(bounds.into_par_iter())
            .for_each_init(
                || Lease::take(pool),
                |lease, (mut p, (t0, t1))| {
                    chunk::<T, W>(x, g, t0, t1, f, &mut p, epi, &mut lease.bufs);
                },
            );
        return;
    }

    // Phase mode: one chunk holding every tile; each phase runs in parallel.
    let pl = th * tw;
    let mut lease = Lease::take(&scratch.pool);
    let bufs = &mut lease.bufs;
    let v = grown(&mut bufs.v, f.cin * a2 * pl);
    v.par_chunks_mut(a2 * pl)
        .enumerate()
        .for_each_init(Vec::new, |ph, (ci, dst)| {
            input_transform::<T, W>(&x[ci * plane..(ci + 1) * plane], g, 0, th, dst, ph);
        });
    let mb = grown(&mut bufs.m, f.cout * a2 * pl);
    products::<T, W>(mb, v, f, pl, true);
    mb.par_chunks(a2 * pl)
        .zip(out.par_chunks_mut(plane))
        .enumerate()
        .for_each_init(Vec::new, |orow, (k, (src, dst))| {
            output_transform::<T, W>(src, g, 0, th, dst, chan_epi(epi, k, plane, 0, w), orow);
        });
}

/// One chunk of tile rows `ty0..ty1`; `pieces[k]` holds its output rows of channel k.
#[allow(clippy::too_many_arguments)]
fn chunk<T: Real, W: Tile>(
    x: &[T],
    g: Geom,
    ty0: usize,
    ty1: usize,
    f: &Filters<T>,
    pieces: &mut [&mut [T]],
    epi: Epilogue<'_, T>,
    bufs: &mut TaskBufs<T>,
) {
    let (m, a2) = (W::M, W::A * W::A);
    let pl = (ty1 - ty0) * g.tw;
    let plane = g.h * g.w;
    let v = grown(&mut bufs.v, g.cin * a2 * pl);
    for (ci, dst) in v.chunks_mut(a2 * pl).enumerate() {
        input_transform::<T, W>(
            &x[ci * plane..(ci + 1) * plane],
            g,
            ty0,
            ty1,
            dst,
            &mut bufs.ph,
        );
    }
    let mb = grown(&mut bufs.m, g.cout * a2 * pl);
    products::<T, W>(mb, v, f, pl, false);
    let y0 = ty0 * m;
    for (k, (src, piece)) in mb.chunks(a2 * pl).zip(pieces.iter_mut()).enumerate() {
        let epi = chan_epi(epi, k, plane, y0, g.w);
        output_transform::<T, W>(src, g, ty0, ty1, piece, epi, &mut bufs.orow);
    }
}

/// The first `n` elements of `buf`, growing it when shorter (shrinking would only make the
/// next, larger chunk zero-fill the buffer again).
fn grown<T: Real>(buf: &mut Vec<T>, n: usize) -> &mut [T] {
    if buf.len() < n {
        buf.resize(n, T::zero());
    }
    &mut buf[..n]
}

/// The α² tile products `M_ξ = V_ξ · U_ξᵀ` (P × K each), stored as `m[k][ξ][p]`.
fn products<T: Real, W: Tile>(mbuf: &mut [T], v: &[T], f: &Filters<T>, pl: usize, parallel: bool) {
    let a2 = W::A * W::A;
    let (cin, cout) = (f.cin, f.cout);
    let dl = Layout {
        rows: pl,
        cols: cout,
        rs: 1,
        cs: a2 * pl,
    };
    let vl = Layout {
        rows: pl,
        cols: cin,
        rs: 1,
        cs: a2 * pl,
    };
    let ul = Layout {
        rows: cin,
        cols: cout,
        rs: 1,
        cs: cin,
    };
    assert!(
        mbuf.len() >= cout * a2 * pl && v.len() >= cin * a2 * pl && f.u.len() == a2 * cout * cin
    );
    if !parallel {
        for xi in 0..a2 {
            let u = &f.u[xi * cout * cin..(xi + 1) * cout * cin];
            matmul(
                &mut mbuf[xi * pl..],
                dl,
                &v[xi * pl..],
                vl,
                u,
                ul,
                false,
                T::one(),
            );
        }
        return;
    }
    let mp = SendPtr(mbuf.as_mut_ptr());
    (0..a2).into_par_iter().for_each(|xi| {
        let u = &f.u[xi * cout * cin..(xi + 1) * cout * cin];
        // SAFETY: product ξ writes exactly the elements `k·α²·P + ξ·P + p`, disjoint from every
        // other ξ, and all of them lie inside `mbuf` (length checked above); `v` and `u` are
        // only read.
        unsafe {
            matmul_raw(
                mp.get().add(xi * pl),
                dl,
                v[xi * pl..].as_ptr(),
                vl,
                u.as_ptr(),
                ul,
                false,
                T::one(),
            )
        };
    });
}

dispatched! {
/// Input transform `V = Bᵀ d B` of one channel for tile rows `ty0..ty1`, into
/// `dst[ξ][p]` with `p = (ty − ty0)·tw + tx`.
fn input_transform<T: Real, W: Tile>(plane: &[T], g: Geom, ty0: usize, ty1: usize, dst: &mut [T], tmp: &mut Vec<T>) => input_transform_body }

/// Body of [`input_transform`], in two separable passes that each vectorise across tiles:
/// every needed input row is split into m phases (`ph[q][t] = padded_row[t·m + q]`, so tile
/// `tx` reads `ph[j mod m][tx + j / m]` contiguously) and transformed along x into
/// `hb[row][ν][tx]`; then columns of α such rows are transformed along y into `dst`.
#[inline(always)]
fn input_transform_body<T: Real, W: Tile>(
    plane: &[T],
    g: Geom,
    ty0: usize,
    ty1: usize,
    dst: &mut [T],
    tmp: &mut Vec<T>,
) {
    let (m, a) = (W::M, W::A);
    let (h, w, tw) = (g.h, g.w, g.tw);
    let nt = ty1 - ty0;
    let pl = nt * tw;
    let nrows = nt * m + 2;
    let pw = tw + 1;
    tmp.resize(m * pw + nrows * a * tw, T::zero());
    let (ph, hb) = tmp.split_at_mut(m * pw);
    assert!(dst.len() >= a * a * pl && hb.len() == nrows * a * tw && ph.len() == m * pw);
    let t_hi = ((w + 1) / m).clamp(1, pw);
    for r in 0..nrows {
        let hrow = &mut hb[r * a * tw..(r + 1) * a * tw];
        let y = (ty0 * m + r) as isize - 1;
        if y < 0 || y as usize >= h {
            hrow.fill(T::zero());
            continue;
        }
        let row = &plane[y as usize * w..(y as usize + 1) * w];
        // Padded column t·m + q holds input column t·m + q − 1 (zero outside 1..=w). Columns
        // t in 1..t_hi lie wholly inside the row; t_hi ≥ 2 implies w ≥ 2m − 1.
        if t_hi > 1 {
            for (k, s) in row[m - 1..].chunks_exact(m).take(t_hi - 1).enumerate() {
                for q in 0..m {
                    // SAFETY: q < m and k + 1 < t_hi ≤ pw, so the index is below m·pw.
                    unsafe { *ph.get_unchecked_mut(q * pw + k + 1) = s[q] };
                }
            }
        }
        for t in std::iter::once(0).chain(t_hi..pw) {
            for q in 0..m {
                let xp = t * m + q;
                ph[q * pw + t] = if xp >= 1 && xp <= w {
                    row[xp - 1]
                } else {
                    T::zero()
                };
            }
        }
        let (php, hp) = (ph.as_ptr(), hrow.as_mut_ptr());
        for tx in 0..tw {
            let mut d = [T::zero(); 6];
            for (j, dj) in d.iter_mut().enumerate().take(a) {
                // SAFETY: j mod m < m and tx + j / m ≤ tw < pw: below m·pw = ph.len().
                *dj = unsafe { *php.add((j % m) * pw + tx + j / m) };
            }
            let v = W::input_1d(d);
            for (nu, vv) in v.iter().enumerate().take(a) {
                // SAFETY: ν·tw + tx < α·tw = hrow.len().
                unsafe { *hp.add(nu * tw + tx) = *vv };
            }
        }
    }
    let (hbp, out) = (hb.as_ptr(), dst.as_mut_ptr());
    for lt in 0..nt {
        for nu in 0..a {
            for tx in 0..tw {
                let mut d = [T::zero(); 6];
                for (i, di) in d.iter_mut().enumerate().take(a) {
                    // SAFETY: row lt·m + i < nrows, so the index is below nrows·α·tw = hb.len().
                    *di = unsafe { *hbp.add(((lt * m + i) * a + nu) * tw + tx) };
                }
                let v = W::input_1d(d);
                for (xi, vv) in v.iter().enumerate().take(a) {
                    // SAFETY: (ξ·α + ν)·P + lt·tw + tx < α²·P ≤ dst.len(), asserted above.
                    unsafe { *out.add((xi * a + nu) * pl + lt * tw + tx) = *vv };
                }
            }
        }
    }
}

dispatched! {
/// Inverse transform `Y = Aᵀ M A` of one output channel for tile rows `ty0..ty1`: reads
/// `src[ξ][p]`, writes rows `ty0·m ..` of the channel into `dst` (row-major, width w),
/// applying the epilogue.
fn output_transform<T: Real, W: Tile>(
    src: &[T],
    g: Geom,
    ty0: usize,
    ty1: usize,
    dst: &mut [T],
    epi: ChanEpi<'_, T>,
    tmp: &mut Vec<T>,
) => output_transform_body }

/// Body of [`output_transform`], in two separable passes that vectorise across tiles: along y
/// into `s[c][ν][tx]`, then along x into m phase rows `q[b][tx]`, which the epilogue
/// interleaves into the output row.
#[inline(always)]
fn output_transform_body<T: Real, W: Tile>(
    src: &[T],
    g: Geom,
    ty0: usize,
    ty1: usize,
    dst: &mut [T],
    epi: ChanEpi<'_, T>,
    tmp: &mut Vec<T>,
) {
    let (m, a) = (W::M, W::A);
    let (h, w, tw) = (g.h, g.w, g.tw);
    let nt = ty1 - ty0;
    let pl = nt * tw;
    tmp.resize(m * a * tw + m * tw, T::zero());
    let (sb, qb) = tmp.split_at_mut(m * a * tw);
    assert!(src.len() >= a * a * pl && sb.len() == m * a * tw && qb.len() == m * tw);
    let srcp = src.as_ptr();
    for lt in 0..nt {
        let sp = sb.as_mut_ptr();
        for nu in 0..a {
            for tx in 0..tw {
                let mut v = [T::zero(); 6];
                for (xi, vv) in v.iter_mut().enumerate().take(a) {
                    // SAFETY: (ξ·α + ν)·P + lt·tw + tx < α²·P ≤ src.len(), asserted above.
                    *vv = unsafe { *srcp.add((xi * a + nu) * pl + lt * tw + tx) };
                }
                let y = W::output_1d(v);
                for (c, yy) in y.iter().enumerate().take(m) {
                    // SAFETY: (c·α + ν)·tw + tx < m·α·tw = sb.len().
                    unsafe { *sp.add((c * a + nu) * tw + tx) = *yy };
                }
            }
        }
        for c in 0..m {
            let y = (ty0 + lt) * m + c;
            if y >= h {
                break;
            }
            let (sp, qp) = (sb.as_ptr(), qb.as_mut_ptr());
            for tx in 0..tw {
                let mut v = [T::zero(); 6];
                for (nu, vv) in v.iter_mut().enumerate().take(a) {
                    // SAFETY: as in the first pass.
                    *vv = unsafe { *sp.add((c * a + nu) * tw + tx) };
                }
                let o = W::output_1d(v);
                for (b, oo) in o.iter().enumerate().take(m) {
                    // SAFETY: b·tw + tx < m·tw = qb.len().
                    unsafe { *qp.add(b * tw + tx) = *oo };
                }
            }
            let r = (y - ty0 * m) * w;
            let d = &mut dst[r..r + w];
            let mask = match epi {
                ChanEpi::Mask(mk) => Some(&mk[r..r + w]),
                _ => None,
            };
            store_row::<T, W>(d, qb, tw, epi, mask);
        }
    }
}

/// Writes one output row from its m phase rows (`q[b][tx]` is column `tx·m + b`), applying
/// the epilogue.
#[inline(always)]
fn store_row<T: Real, W: Tile>(
    d: &mut [T],
    q: &[T],
    tw: usize,
    epi: ChanEpi<'_, T>,
    mask: Option<&[T]>,
) {
    let m = W::M;
    let w = d.len();
    assert!(q.len() >= m * tw && tw * m >= w);
    let qp = q.as_ptr();
    // SAFETY (all unchecked reads): column x = tx·m + b < w ≤ tw·m gives tx < tw, b < m, so
    // b·tw + tx < m·tw ≤ q.len().
    let at = |x: usize| unsafe { *qp.add((x % m) * tw + x / m) };
    let full = w / m * m;
    let zero = T::zero();
    match (epi, mask) {
        (ChanEpi::Mask(_), Some(mk)) => {
            for (tx, (ch, mc)) in d[..full]
                .chunks_exact_mut(m)
                .zip(mk[..full].chunks_exact(m))
                .enumerate()
            {
                for b in 0..m {
                    ch[b] = if mc[b] > zero { at(tx * m + b) } else { zero };
                }
            }
            for x in full..w {
                d[x] = if mk[x] > zero { at(x) } else { zero };
            }
        }
        (ChanEpi::Bias(bias), _) => {
            for (tx, ch) in d[..full].chunks_exact_mut(m).enumerate() {
                for b in 0..m {
                    ch[b] = at(tx * m + b) + bias;
                }
            }
            for x in full..w {
                d[x] = at(x) + bias;
            }
        }
        (ChanEpi::BiasRelu(bias), _) => {
            for (tx, ch) in d[..full].chunks_exact_mut(m).enumerate() {
                for b in 0..m {
                    ch[b] = (at(tx * m + b) + bias).max(zero);
                }
            }
            for x in full..w {
                d[x] = (at(x) + bias).max(zero);
            }
        }
        _ => {
            for (tx, ch) in d[..full].chunks_exact_mut(m).enumerate() {
                for b in 0..m {
                    ch[b] = at(tx * m + b);
                }
            }
            for x in full..w {
                d[x] = at(x);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Bᵀ and Aᵀ as matrices, to check the hand-written 1-D transforms against.
    const F2_BT: [f64; 16] = [
        1., 0., -1., 0., 0., 1., 1., 0., 0., -1., 1., 0., 0., 1., 0., -1.,
    ];
    const F2_AT: [f64; 8] = [1., 1., 1., 0., 0., 1., -1., -1.];
    const F4_BT: [f64; 36] = [
        4., 0., -5., 0., 1., 0., 0., -4., -4., 1., 1., 0., 0., 4., -4., -1., 1., 0., 0., -2., -1.,
        2., 1., 0., 0., 2., -1., -2., 1., 0., 0., 4., 0., -5., 0., 1.,
    ];
    const F4_AT: [f64; 24] = [
        1., 1., 1., 1., 1., 0., 0., 1., -1., 2., -2., 0., 0., 1., 1., 4., 4., 0., 0., 1., -1., 8.,
        -8., 1.,
    ];

    fn check_1d<W: Tile>(bt: &[f64], at: &[f64]) {
        let (m, a) = (W::M, W::A);
        let d: [f64; 6] = [0.3, -1.2, 0.7, 2.1, -0.4, 0.9];
        let g = [0.5, -0.25, 1.5];
        let bd = W::input_1d(d);
        for r in 0..a {
            let want: f64 = (0..a).map(|j| bt[r * a + j] * d[j]).sum();
            assert!((bd[r] - want).abs() < 1e-12, "input transform row {r}");
        }
        let mut e = [0.0; 6];
        for r in 0..a {
            let gg: f64 = (0..3).map(|s| W::G[r * 3 + s] * g[s]).sum();
            e[r] = gg * bd[r];
        }
        let y = W::output_1d(e);
        for i in 0..m {
            let want_at: f64 = (0..a).map(|j| at[i * a + j] * e[j]).sum();
            assert!((y[i] - want_at).abs() < 1e-12, "output transform row {i}");
            // F(m, 3) computes the correlation y[i] = Σ_k d[i + k] g[k].
            let corr: f64 = (0..3).map(|k| d[i + k] * g[k]).sum();
            assert!(
                (y[i] - corr).abs() < 1e-12,
                "F({m},3) output {i}: {} vs {corr}",
                y[i]
            );
        }
    }

    #[test]
    fn one_dimensional_f2_transforms_compute_a_correlation() {
        check_1d::<F2>(&F2_BT, &F2_AT);
    }

    #[test]
    fn one_dimensional_f4_transforms_compute_a_correlation() {
        check_1d::<F4>(&F4_BT, &F4_AT);
    }
}
