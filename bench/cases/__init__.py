"""Benchmark cases, one module per cvlib topic; each defines ``CASES``."""
