"""Benchmarks: cvlib against the library a user would otherwise reach for (``make bench``)."""
