/* Timing of the expensive renderer, for `mmm-cli bench`. */
#pragma once

/* Milliseconds per full N–Ay draw (frame, data, overlay) of a synthetic n_delta × n_beta grid
 * into a 1280 × 800 image surface: the mean of several draws after a warm-up one. Returns a
 * negative value when the grid or the surface cannot be made. */
double mmm_plot_bench_mmd_ms (int n_delta, int n_beta);
