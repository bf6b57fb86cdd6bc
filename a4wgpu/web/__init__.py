"""The WGSL port in a browser: ``a4wgpu export`` writes a static WebGPU page of a scene, and
``a4wgpu check-wgsl`` compiles WGSL with Chromium's Tint (WebGPU's own compiler, which enforces
the uniformity rules naga in wgpu 0.32 does not).

Everything here is optional at run time: the package renders without a browser.  Only
``check-wgsl`` and the test suite start one (headless Chromium, found by :mod:`.chromium`).
"""
