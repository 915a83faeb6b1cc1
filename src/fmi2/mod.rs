//! FMI 2.0 co-simulation C ABI (placeholder until the FMI layer lands).
