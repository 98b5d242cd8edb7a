//! PNG plotting helpers (plotters, bitmap backend, embedded DejaVu Sans font).
