//! Circular-in-x, valid-in-y depth-wise correlation with kernels given as sums of separable
//! terms: `K = Σₐ colₐ ⊗ rowₐ`. For a `K × K` kernel of rank `k0` this costs `2·k0·K`
//! multiply-adds per pixel instead of `K²`, which is what makes 8192² maps from a 256²
//! capture (129 × 129 kernels) affordable.

use rayon::prelude::*;

use super::kernel::Resampled;

/// Same contract as [`crate::prior::depthwise::correlate_rows`], one [`Resampled`] kernel per
/// channel (all of one size).
pub fn correlate_rows(
    input: &[f32],
    c: usize,
    width: usize,
    kernels: &[Resampled],
    bias: &[f32],
) -> Vec<f32> {
    let size = kernels[0].size;
    let rows_in = input.len() / (c * width);
    let rows_out = rows_in + 1 - size;
    let r = size / 2;
    let mut out = vec![0f32; c * rows_out * width];
    out.par_chunks_mut(rows_out * width)
        .enumerate()
        .for_each(|(ch, plane_out)| {
            let plane_in = &input[ch * rows_in * width..(ch + 1) * rows_in * width];
            let kern = &kernels[ch];
            plane_out.fill(bias[ch]);
            let mut tmp = vec![0f32; rows_in * width];
            for a in 0..kern.rank {
                let row_f = &kern.row[a * size..(a + 1) * size];
                let col_f = &kern.col[a * size..(a + 1) * size];
                if col_f.iter().all(|&v| v == 0.0) || row_f.iter().all(|&v| v == 0.0) {
                    continue;
                }
                // Horizontal pass, circular.
                tmp.par_chunks_mut(width).enumerate().for_each(|(y, trow)| {
                    let src = &plane_in[y * width..(y + 1) * width];
                    let mut padded = Vec::with_capacity(width + size - 1);
                    for xx in 0..width + size - 1 {
                        padded.push(src[(xx + width * (r / width + 1) - r) % width]);
                    }
                    trow.fill(0.0);
                    for (v, &wt) in row_f.iter().enumerate() {
                        if wt == 0.0 {
                            continue;
                        }
                        for (t, &p) in trow.iter_mut().zip(&padded[v..v + width]) {
                            *t += wt * p;
                        }
                    }
                });
                // Vertical pass, valid.
                plane_out
                    .par_chunks_mut(width)
                    .enumerate()
                    .for_each(|(y, orow)| {
                        for (u, &wt) in col_f.iter().enumerate() {
                            if wt == 0.0 {
                                continue;
                            }
                            for (o, &t) in orow
                                .iter_mut()
                                .zip(&tmp[(y + u) * width..(y + u + 1) * width])
                            {
                                *o += wt * t;
                            }
                        }
                    });
            }
        });
    out
}
