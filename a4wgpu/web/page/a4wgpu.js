// a4wgpu's exported page: draws the scene of window.A4WGPU_SCENE (written by `a4wgpu export`)
// with WebGPU, as the offscreen renderer does (a4wgpu/backends/gpu.py): the same assembled WGSL
// modules, bind groups 0 (frame) / 1 (object) / 2 (material: uniform, sampler, textures), and
// the draw state, vertex layout, sampler state, target and clear colour of the frame
// description (a4wgpu/backends/frame.py), which scene.js carries as data: this script states
// none of them.  The target is then copied texel for texel into a canvas of its format, so the
// page shows the PNG's linear values.
//
// The camera and exposure keys are those of `a4wgpu view` (a4wgpu/viewer/camera_control.py,
// whose constants arrive in scene.controls).  For tools: window.a4wgpu.ready (resolved once the
// first frame is drawn, rejected with the reason when the page cannot draw) and
// window.a4wgpu.readPixels() -> {width, height, data: base64 RGBA, row 0 at the top} (the
// offscreen target), window.a4wgpu.readCanvas() -> the same of a frame drawn now, read from
// the canvas's current texture (what the page hands the compositor), window.a4wgpu.drawnObjects
// (the names of the objects the last frame drew: those outside the view frustum are left out,
// as the offscreen renderer leaves them out; window.a4wgpu.culling = false draws them all).
"use strict";

(() => {
  const api = {};
  let resolveReady, rejectReady, settled = false;
  api.ready = new Promise((resolve, reject) => { resolveReady = resolve; rejectReady = reject; });
  api.ready.catch(() => {});  // the message is on the page; awaiting callers still see it
  // Callable at once: they wait for the first frame (and fail as ready does).
  let readPixels = null, readCanvas = null, redraw = null;
  api.readPixels = async () => { await api.ready; return readPixels(); };
  api.readCanvas = async () => { await api.ready; return readCanvas(); };
  api.draw = async () => { await api.ready; return redraw(); };
  window.a4wgpu = api;

  const NO_WEBGPU =
    "This browser has no WebGPU (navigator.gpu is missing), so the scene cannot be drawn. " +
    "Use a browser with WebGPU: Chrome or Edge 113+ (on Linux start it with " +
    "--enable-unsafe-webgpu, or enable chrome://flags/#enable-unsafe-webgpu), Safari 26+, or " +
    "Firefox 141+ on Windows; the page must come from https://, http://localhost or a file.";
  const NO_ADAPTER =
    "This browser has WebGPU, but it offered no adapter (requestAdapter() returned null): the " +
    "GPU is blocklisted or WebGPU is disabled. In Chrome or Chromium start it with " +
    "--enable-unsafe-webgpu (needed for software adapters such as SwiftShader), or enable " +
    "chrome://flags/#enable-unsafe-webgpu, then reload.";

  function show(text, isError) {
    const box = document.getElementById("message");
    box.textContent = text;
    box.className = isError ? "error" : "";
    box.hidden = !text;
  }

  // Browsers offer WebGPU only to secure contexts: served over plain HTTP from another
  // machine, navigator.gpu is missing although the browser has WebGPU.
  const INSECURE = () =>
    `This page came over plain HTTP from ${location.host}, and browsers offer WebGPU only to ` +
    "secure origins (https://, http://localhost or a file), so the scene cannot be drawn. " +
    "Serve it over HTTPS, open it on the serving machine as http://localhost, or open " +
    "index.html from disk.";

  // Chromium on Linux (headless, or headed under X11/Wayland) with its default GL compositor
  // cannot present a WebGPU canvas: the device is lost at the first getCurrentTexture() with
  // this text.
  const LINUX_HINT =
    " (Chromium on Linux presents a WebGPU canvas through ANGLE on Vulkan: start it with " +
    "--enable-unsafe-webgpu --use-angle=vulkan --enable-features=Vulkan,VulkanFromANGLE; " +
    "headless without a GPU, with --enable-unsafe-webgpu --use-angle=swiftshader " +
    "--enable-features=Vulkan --use-vulkan=swiftshader.)";

  function fail(message) {
    const ua = navigator.userAgent;
    if (/external Instance reference|device was lost/.test(message) && ua.includes("Linux") &&
        /Chrom(e|ium)\//.test(ua)) {
      message += LINUX_HINT;
    }
    show(message, true);
    const status = document.getElementById("status");
    if (status) status.textContent = "stopped: the scene cannot be drawn (see above)";
    console.error("a4wgpu: " + message);
    if (!settled) { settled = true; rejectReady(new Error(message)); }
  }

  // ---- 4x4 matrices: row-major arrays of 16 float64 numbers, column vectors (p' = M p) ----

  const mat = {
    identity() { return [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]; },
    mul(a, b) {
      const out = new Array(16).fill(0);
      for (let r = 0; r < 4; r++) {
        for (let c = 0; c < 4; c++) {
          let s = 0;
          for (let k = 0; k < 4; k++) s += a[r * 4 + k] * b[k * 4 + c];
          out[r * 4 + c] = s;
        }
      }
      return out;
    },
    // Gauss-Jordan with partial pivoting (as LAPACK's getrf/getri, up to rounding).
    inverse(m) {
      const a = m.slice(), inv = mat.identity();
      for (let c = 0; c < 4; c++) {
        let p = c;
        for (let r = c + 1; r < 4; r++) if (Math.abs(a[r * 4 + c]) > Math.abs(a[p * 4 + c])) p = r;
        if (a[p * 4 + c] === 0) throw new Error("singular camera matrix");
        for (let k = 0; k < 4; k++) {
          [a[c * 4 + k], a[p * 4 + k]] = [a[p * 4 + k], a[c * 4 + k]];
          [inv[c * 4 + k], inv[p * 4 + k]] = [inv[p * 4 + k], inv[c * 4 + k]];
        }
        const d = a[c * 4 + c];
        for (let k = 0; k < 4; k++) { a[c * 4 + k] /= d; inv[c * 4 + k] /= d; }
        for (let r = 0; r < 4; r++) {
          if (r === c) continue;
          const f = a[r * 4 + c];
          if (f === 0) continue;
          for (let k = 0; k < 4; k++) {
            a[r * 4 + k] -= f * a[c * 4 + k];
            inv[r * 4 + k] -= f * inv[c * 4 + k];
          }
        }
      }
      return inv;
    },
    translation(v) { const m = mat.identity(); m[3] = v[0]; m[7] = v[1]; m[11] = v[2]; return m; },
    // Rotation by `degrees` about the unit `axis` (Rodrigues), as camera_control.rotation.
    rotation(axis, degrees) {
      const [x, y, z] = axis, t = degrees * Math.PI / 180;
      const c = Math.cos(t), s = Math.sin(t), k = 1 - Math.cos(t);
      return [
        c + x * x * k, x * y * k - z * s, x * z * k + y * s, 0,
        y * x * k + z * s, c + y * y * k, y * z * k - x * s, 0,
        z * x * k - y * s, z * y * k + x * s, c + z * z * k, 0,
        0, 0, 0, 1,
      ];
    },
  };

  // ---- the viewer's camera controller (a port of camera_control.CameraController) ----

  class Controller {
    constructor(world, exposure, controls) {
      this.homeWorld = world.slice();
      this.homeExposure = exposure;
      this.k = controls;
      this.orbit = false;
      this.held = new Set();
      this.dragFrom = null;
      this.beforeShift = null;
      this.reset();
    }
    reset() { this.world = this.homeWorld.slice(); this.exposure = this.homeExposure; }
    get atHome() {
      return this.exposure === this.homeExposure &&
        this.world.every((v, i) => v === this.homeWorld[i]);
    }
    get moving() {
      for (const key of this.held) if (key in this.k.moveKeys || key in this.k.turnKeys) return true;
      return false;
    }
    // Press `key`; returns the one-shot action it did, else null.
    keyDown(key) {
      key = key.toLowerCase();
      const exposureKey = this.k.exposureUpKeys.includes(key) || this.k.exposureDownKeys.includes(key);
      if (key in this.k.moveKeys || key in this.k.turnKeys) {
        this.beforeShift = key === "shift" && !this.moving ? this.world.slice() : null;
      }
      this.held.add(key);
      // Shift held for "+" (Shift+=) is a modifier, not "down": back to where Shift began.
      if (exposureKey && this.held.has("shift")) {
        this.held.delete("shift");
        if (this.beforeShift) { this.world = this.beforeShift; this.beforeShift = null; }
      }
      if (key === "o") { this.orbit = true; return "orbit"; }
      if (key === "f") { this.orbit = false; return "fly"; }
      if (key === "r") { this.reset(); return "reset"; }
      if (this.k.exposureUpKeys.includes(key)) { this.exposure *= this.k.exposureStep; return "exposure"; }
      if (this.k.exposureDownKeys.includes(key)) { this.exposure /= this.k.exposureStep; return "exposure"; }
      return null;
    }
    keyUp(key) { this.held.delete(key.toLowerCase()); }
    pointerDown(x, y) { this.dragFrom = [x, y]; }
    pointerUp() { this.dragFrom = null; }
    pointerMove(x, y) {
      if (this.dragFrom === null) return;
      this.beforeShift = null;
      const dx = x - this.dragFrom[0], dy = y - this.dragFrom[1];
      this.dragFrom = [x, y];
      const d = this.k.dragDegreesPerPixel;
      this.rotate([-dy * d, -dx * d, 0]);
    }
    // dy as the viewer's wheel: negative = scroll up = forward, wheelNotch per notch.
    wheel(dy) {
      this.beforeShift = null;
      const notches = -dy / this.k.wheelNotch;
      this.translate([0, 0, -this.k.zoomStep * notches]);
    }
    update(dt) {
      if (dt <= 0) return;
      const move = [0, 0, 0], turn = [0, 0, 0];
      let moved = false, turned = false;
      for (const key of this.held) {
        const m = this.k.moveKeys[key], t = this.k.turnKeys[key];
        if (m) { for (let i = 0; i < 3; i++) move[i] += m[i]; moved = true; }
        if (t) { for (let i = 0; i < 3; i++) turn[i] += t[i]; turned = true; }
      }
      if (moved && move.some((v) => v !== 0)) this.translate(move.map((v) => v * (this.k.moveSpeed * dt)));
      if (turned && turn.some((v) => v !== 0)) this.rotate(turn.map((v) => v * (this.k.turnSpeed * dt)));
    }
    // Move by camera-space `local` in world units (the axes normalised), orientation kept.
    translate(local) {
      const w = this.world, offset = [0, 0, 0];
      for (let c = 0; c < 3; c++) {
        const n = Math.hypot(w[c], w[4 + c], w[8 + c]);
        for (let r = 0; r < 3; r++) offset[r] += (w[r * 4 + c] / n) * local[c];
      }
      this.world = mat.mul(mat.translation(offset), this.world);
    }
    // Rotate by the camera-space rotation vector `deg`: about the eye (fly) or the origin (orbit).
    rotate(deg) {
      const angle = Math.hypot(deg[0], deg[1], deg[2]);
      if (angle === 0) return;
      const local = mat.rotation(deg.map((v) => v / angle), angle);
      if (!this.orbit) { this.world = mat.mul(this.world, local); return; }
      const frame = mat.identity();
      for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) frame[r * 4 + c] = this.world[r * 4 + c];
      this.world = mat.mul(mat.mul(mat.mul(frame, local), mat.inverse(frame)), this.world);
    }
  }

  // ---- data ----

  async function decodeData(text) {
    if (Uint8Array.fromBase64) return Uint8Array.fromBase64(text);
    const response = await fetch("data:application/octet-stream;base64," + text);
    return new Uint8Array(await response.arrayBuffer());
  }

  // Image i's file bytes: inline in a single-file page (window.A4WGPU_IMAGES), else from its
  // script beside the page (images/…js calls window.A4WGPU_IMAGE(i, base64)).  Scripts, not
  // fetch(): a page opened from disk may not fetch files, nor copy an <img> of one to WebGPU.
  const imageWaiting = new Map();
  window.A4WGPU_IMAGE = (index, text) => {
    const waiting = imageWaiting.get(index);
    if (waiting) { imageWaiting.delete(index); waiting.resolve(text); }
  };
  function imageBytes(index) {
    if (window.A4WGPU_IMAGES) return decodeData(window.A4WGPU_IMAGES[index]);
    const src = window.A4WGPU_IMAGE_FILES[index];
    const text = new Promise((resolve, reject) => {
      imageWaiting.set(index, { resolve });
      const script = document.createElement("script");
      script.src = src;
      script.async = true;
      script.onload = () => {
        script.remove();
        if (imageWaiting.has(index)) reject(new Error(`${src} did not hand over its image: export the page again`));
      };
      script.onerror = () => reject(new Error(`${src} did not load: keep the images folder next to index.html, a4wgpu.js and scene.js`));
      document.head.appendChild(script);
    });
    return text.then(decodeData);
  }

  function toBase64(bytes) {
    if (bytes.toBase64) return bytes.toBase64();
    let s = "";
    for (let i = 0; i < bytes.length; i += 0x8000) {
      s += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
    }
    return btoa(s);
  }

  // ---- the renderer ----

  async function start() {
    const scene = window.A4WGPU_SCENE;
    if (!scene || typeof window.A4WGPU_DATA !== "string") {
      return fail("scene.js did not load: keep index.html, a4wgpu.js and scene.js together.");
    }
    if (!navigator.gpu) return fail(window.isSecureContext === false ? INSECURE() : NO_WEBGPU);
    const timings = api.timings = { start: performance.now() };  // ms since navigation
    // Every image is loaded and decoded at once, in parallel and off the main thread
    // (createImageBitmap of a Blob), while the device, modules and pipelines are made.
    // Decoded as stored: no colour-space conversion and no premultiplication (the texels are
    // linear data, as in the renderer).
    const bitmaps = scene.textures.map((t) => t.images.map(([index, type]) =>
      imageBytes(index).then((bytes) => createImageBitmap(new Blob([bytes], { type }),
        { colorSpaceConversion: "none", premultiplyAlpha: "none" }))));
    bitmaps.flat().forEach((p) => p.catch(() => {}));  // reported where awaited
    const adapter = await navigator.gpu.requestAdapter();
    if (!adapter) return fail(NO_ADAPTER);
    const device = await adapter.requestDevice();
    device.addEventListener("uncapturederror", (e) => fail("WebGPU error: " + e.error.message));
    device.lost.then((info) => { if (info.reason !== "destroyed") fail("the WebGPU device was lost: " + info.message); });
    timings.device = performance.now();
    const data = await decodeData(window.A4WGPU_DATA);
    timings.data = performance.now();
    const bytes = ([offset, length]) => data.subarray(offset, offset + length);
    const { width, height } = scene;
    const U = GPUBufferUsage, T = GPUTextureUsage, S = GPUShaderStage;

    const buffer = (range, usage) => {
      const src = bytes(range);
      const b = device.createBuffer({ size: Math.max(4, Math.ceil(src.length / 4) * 4), usage: usage | U.COPY_DST });
      device.queue.writeBuffer(b, 0, src);
      return b;
    };
    const uniformLayout = device.createBindGroupLayout({
      entries: [{ binding: 0, visibility: S.VERTEX | S.FRAGMENT, buffer: { type: "uniform" } }],
    });
    const sampler = device.createSampler(scene.sampler);

    // Modules (one per WGSL variant, two per GLSL one): a compile error or warning is shown,
    // not swallowed.
    const modules = await Promise.all(scene.modules.map(async (m) => {
      const module = device.createShaderModule({ label: m.name, code: m.code });
      const info = await module.getCompilationInfo();
      const bad = info.messages.filter((x) => x.type !== "info");
      if (bad.length) {
        throw new Error(`WGSL of ${m.name}: ` + bad.map((x) => `${x.type} at line ${x.lineNum}:${x.linePos} of the module: ${x.message}`).join("; "));
      }
      return module;
    }));
    timings.modules = performance.now();
    const pipelineStates = api.pipelineStates = [];  // what each pipeline was built with
    const pipelinesMade = Promise.all(scene.pipelines.map(async (p) => {
      const materialLayout = device.createBindGroupLayout({
        entries: p.material.map((e) => {
          const entry = { binding: e.binding, visibility: S.VERTEX | S.FRAGMENT };
          if (e.type === "uniform") entry.buffer = { type: "uniform" };
          else if (e.type === "sampler") entry.sampler = { type: "filtering" };
          else entry.texture = { sampleType: "float", viewDimension: e.type };
          return entry;
        }),
      });
      // The fixed state and vertex buffers as shipped (frame.pipeline_state, camelCase).
      const { buffers, primitive, depthStencil, multisample, targets } = p.state;
      pipelineStates.push({ buffers, primitive, depthStencil, multisample, targets });
      const pipeline = await device.createRenderPipelineAsync({
        label: p.key,
        layout: device.createPipelineLayout({ bindGroupLayouts: [uniformLayout, uniformLayout, materialLayout] }),
        vertex: { module: modules[p.vertex[0]], entryPoint: p.vertex[1], buffers },
        primitive, depthStencil, multisample,
        fragment: { module: modules[p.fragment[0]], entryPoint: p.fragment[1], targets },
      });
      return { pipeline, materialLayout };
    }));

    pipelinesMade.then(() => { timings.pipelines = performance.now(); }, () => {});

    // Textures travel as PNG/JPEG files (decoded above), each uploaded as soon as it is
    // decoded; 2D images flipped at upload (row 0 = v 0, the file's bottom row).  An opaque
    // image goes through a 2-D canvas (exact: premultiplying alpha 255 changes nothing) and
    // writeTexture; one with alpha through copyExternalImageToTexture, exact too but, on a
    // software adapter, about ten times slower.
    const scratch = new OffscreenCanvas(1, 1).getContext("2d", { willReadFrequently: true });
    const texturesMade = Promise.all(scene.textures.map(async (t, index) => {
      const texture = device.createTexture({
        label: t.name, size: [t.width, t.height, t.layers], format: "rgba8unorm",
        usage: T.TEXTURE_BINDING | T.COPY_DST | T.RENDER_ATTACHMENT,
      });
      await Promise.all(bitmaps[index].map(async (decoded, layer) => {
        const bitmap = await decoded;
        if (bitmap.width !== t.width || bitmap.height !== t.height) {
          throw new Error(`texture ${t.name}: the browser decoded ${bitmap.width}×${bitmap.height}, not ${t.width}×${t.height}`);
        }
        const origin = [0, 0, layer], size = [t.width, t.height];
        if (!t.images[layer][2]) {
          device.queue.copyExternalImageToTexture({ source: bitmap, flipY: t.flipY },
            { texture, origin, premultipliedAlpha: false }, size);
        } else {
          const canvas = scratch.canvas;
          if (canvas.width !== t.width || canvas.height !== t.height) {
            canvas.width = t.width;
            canvas.height = t.height;
          }
          scratch.drawImage(bitmap, 0, 0);
          let rgba = scratch.getImageData(0, 0, t.width, t.height).data;
          if (t.flipY) {
            const row = t.width * 4, flipped = new Uint8Array(rgba.length);
            for (let y = 0; y < t.height; y++) {
              flipped.set(rgba.subarray(y * row, (y + 1) * row), (t.height - 1 - y) * row);
            }
            rgba = flipped;
          }
          device.queue.writeTexture({ texture, origin }, rgba, { bytesPerRow: t.width * 4 }, size);
        }
        bitmap.close();
      }));
      return texture.createView({ dimension: t.cube ? "cube" : "2d" });
    }));
    texturesMade.then(() => { timings.textures = performance.now(); }, () => {});
    const [pipelines, textures] = await Promise.all([pipelinesMade, texturesMade]);

    const vertexBuffers = new Map();  // shared ranges (a mesh drawn twice) upload once
    const vertexBuffer = (range, usage) => {
      const key = range.join(":");
      if (!vertexBuffers.has(key)) vertexBuffers.set(key, buffer(range, usage));
      return vertexBuffers.get(key);
    };
    const draws = scene.draws.map((d) => {
      const { pipeline, materialLayout } = pipelines[d.pipeline];
      // d.material: the Material block, null where the pipeline binds none
      const material = d.material ? [{ binding: 0, resource: { buffer: buffer(d.material, U.UNIFORM) } }] : [];
      if (d.textures.length) material.push({ binding: 1, resource: sampler });
      for (const [binding, index] of d.textures) material.push({ binding, resource: textures[index] });
      return {
        name: d.name,
        sphere: d.sphere,
        pipeline,
        vertex: d.vertex.map((r) => vertexBuffer(r, U.VERTEX)),
        index: vertexBuffer(d.index, U.INDEX),
        count: d.count,
        object: device.createBindGroup({ layout: uniformLayout, entries: [{ binding: 0, resource: { buffer: buffer(d.object, U.UNIFORM) } }] }),
        material: device.createBindGroup({ layout: materialLayout, entries: material }),
      };
    });

    const homeFrame = new Float32Array(bytes(scene.frame.data).slice().buffer);
    const frameBuffer = buffer(scene.frame.data, U.UNIFORM);
    const frameGroup = device.createBindGroup({ layout: uniformLayout, entries: [{ binding: 0, resource: { buffer: frameBuffer } }] });
    const target = device.createTexture({ size: [width, height], format: scene.targetFormat, usage: T.RENDER_ATTACHMENT | T.COPY_SRC });
    const depth = device.createTexture({ size: [width, height], format: scene.depthFormat, usage: T.RENDER_ATTACHMENT });
    const canvas = document.getElementById("view");
    canvas.width = width;
    canvas.height = height;
    const context = canvas.getContext("webgpu");
    context.configure({ device, format: scene.targetFormat, usage: T.RENDER_ATTACHMENT | T.COPY_DST | T.COPY_SRC, alphaMode: "opaque" });
    const controller = new Controller(scene.frame.world, scene.frame.exposure, scene.controls);

    // The controller's camera: eye (camera-to-world), view and projection·view, with
    // positions relative to the exported render origin (interface.FrameValues).
    function cameraMatrices() {
      const eye = controller.world.slice();
      for (let r = 0; r < 3; r++) eye[r * 4 + 3] -= scene.frame.origin[r];
      const view = mat.inverse(eye);
      return { eye, view, vp: mat.mul(scene.frame.proj, view) };
    }

    // The frame block for the controller's camera: the exported bytes at the scene's own
    // camera, else those bytes with view, projection·view, eye and exposure recomputed.
    function frameFloats() {
      const f = homeFrame.slice();
      if (controller.atHome) return f;
      const at = scene.frame.floats;
      const { eye, view, vp } = cameraMatrices();
      for (let c = 0; c < 4; c++) {
        for (let r = 0; r < 4; r++) {  // WGSL matrices are column-major
          f[at.mView + c * 4 + r] = view[r * 4 + c];
          f[at.mViewProjection + c * 4 + r] = vp[r * 4 + c];
        }
      }
      for (let r = 0; r < 3; r++) f[at.worldCam + r] = eye[r * 4 + 3];
      f[at.exposure] = controller.exposure;
      return f;
    }

    // Frustum culling as resources/culling.py: an object whose bounding sphere (d.sphere, from
    // the bundle) lies entirely outside one of the six clip planes of projection·view
    // (Gribb–Hartmann, WebGPU's depth range 0..1, unit normals) covers no sample; left out.
    function inView() {
      const m = cameraMatrices().vp, row = (r) => m.slice(r * 4, r * 4 + 4);
      const [r0, r1, r2, r3] = [0, 1, 2, 3].map(row);
      const planes = [r3.map((v, i) => v + r0[i]), r3.map((v, i) => v - r0[i]),
        r3.map((v, i) => v + r1[i]), r3.map((v, i) => v - r1[i]), r2, r3.map((v, i) => v - r2[i])]
        .map((p) => { const n = Math.hypot(p[0], p[1], p[2]) || 1; return p.map((v) => v / n); });
      return (s) => !api.culling || !planes.some((p) => p[0] * s[0] + p[1] * s[1] + p[2] * s[2] + p[3] < -s[3]);
    }
    api.culling = true;  // tools may turn it off to see that culled objects draw nothing

    // `also(encoder, canvasTexture)`: more commands in the frame's submission (readCanvas).
    function draw(also) {
      device.queue.writeBuffer(frameBuffer, 0, frameFloats());
      const encoder = device.createCommandEncoder();
      const pass = encoder.beginRenderPass({
        colorAttachments: [{ view: target.createView(), clearValue: scene.clear, loadOp: "clear", storeOp: "store" }],
        depthStencilAttachment: { view: depth.createView(), depthClearValue: 1, depthLoadOp: "clear", depthStoreOp: "store" },
      });
      pass.setBindGroup(0, frameGroup);
      const shows = inView();
      api.drawnObjects = [];
      for (const d of draws) {
        if (!shows(d.sphere)) continue;
        api.drawnObjects.push(d.name);
        pass.setPipeline(d.pipeline);
        pass.setBindGroup(1, d.object);
        pass.setBindGroup(2, d.material);
        d.vertex.forEach((b, slot) => pass.setVertexBuffer(slot, b));
        pass.setIndexBuffer(d.index, "uint32");
        pass.drawIndexed(d.count);
      }
      pass.end();
      const shown = context.getCurrentTexture();
      encoder.copyTextureToTexture({ texture: target }, { texture: shown }, [width, height]);
      if (also) also(encoder, shown);
      device.queue.submit([encoder.finish()]);
      status();
    }

    function status() {
      const mode = controller.orbit ? "orbit" : "fly";
      document.getElementById("status").textContent =
        `${scene.scene} — ${width}×${height} — exposure ${controller.exposure.toFixed(2)} — ${mode}`;
    }

    // Held keys animate: draw every animation frame while one is down, else only on change.
    let animating = false, last = 0;
    function tick(time) {
      const dt = Math.min((time - last) / 1000, 0.1);
      last = time;
      controller.update(dt);
      draw();
      if (controller.moving) requestAnimationFrame(tick); else animating = false;
    }
    function animate() {
      if (animating || !controller.moving) return;
      animating = true;
      last = performance.now();
      requestAnimationFrame(tick);
    }
    const handled = (key) => key in scene.controls.moveKeys || key in scene.controls.turnKeys ||
      ["o", "f", "r", "h"].includes(key) || scene.controls.exposureUpKeys.includes(key) ||
      scene.controls.exposureDownKeys.includes(key);
    // Keys by physical key (KeyboardEvent.code), as the window viewer's: "=" is the key that
    // Shift turns into "+", whatever the layout prints on it.
    const keyName = (e) => {
      const c = e.code;
      if (/^Key[A-Z]$/.test(c)) return c.slice(3).toLowerCase();
      if (c === "ShiftLeft" || c === "ShiftRight") return "shift";
      return { Space: " ", Equal: "=", NumpadAdd: "+", Minus: "-", NumpadSubtract: "-",
        ArrowUp: "arrowup", ArrowDown: "arrowdown", ArrowLeft: "arrowleft",
        ArrowRight: "arrowright" }[c] ?? e.key.toLowerCase();
    };
    window.addEventListener("keydown", (e) => {
      const key = keyName(e);
      if (!handled(key) || e.ctrlKey || e.metaKey || e.altKey) return;
      e.preventDefault();
      if (e.repeat) return;
      if (key === "h") { document.getElementById("keys").hidden ^= true; return; }
      if (controller.keyDown(key)) draw();
      animate();
    });
    window.addEventListener("keyup", (e) => controller.keyUp(keyName(e)));
    window.addEventListener("blur", () => controller.held.clear());
    canvas.addEventListener("pointerdown", (e) => {
      if (e.button !== 0) return;
      canvas.setPointerCapture(e.pointerId);
      controller.pointerDown(e.clientX, e.clientY);
    });
    canvas.addEventListener("pointerup", () => controller.pointerUp());
    canvas.addEventListener("pointermove", (e) => {
      if (controller.dragFrom === null) return;
      controller.pointerMove(e.clientX, e.clientY);
      draw();
    });
    canvas.addEventListener("wheel", (e) => {
      e.preventDefault();
      const lines = e.deltaMode === 1 ? 100 / 3 : e.deltaMode === 2 ? 100 * 10 : 1;
      controller.wheel(e.deltaY * lines);
      draw();
    }, { passive: false });

    api.controller = controller;
    api.info = { vendor: adapter.info.vendor, architecture: adapter.info.architecture,
      device: adapter.info.device, description: adapter.info.description,
      fallback: adapter.info.isFallbackAdapter ?? adapter.isFallbackAdapter };
    api.frameUniforms = () => Array.from(frameFloats());
    // Draw now (after changing api.controller) and wait until the GPU has finished.
    redraw = async () => { draw(); await device.queue.onSubmittedWorkDone(); };
    // RGBA rows of `texture` (row 0 at the top) copied by `copy(encoder, staging, bytesPerRow)`.
    async function readBack(copy) {
      const bytesPerRow = Math.ceil(width * 4 / 256) * 256;
      const staging = device.createBuffer({ size: bytesPerRow * height, usage: U.COPY_DST | U.MAP_READ });
      copy(staging, bytesPerRow);
      await staging.mapAsync(GPUMapMode.READ);
      const padded = new Uint8Array(staging.getMappedRange());
      const rgba = new Uint8Array(width * height * 4);
      for (let y = 0; y < height; y++) {
        rgba.set(padded.subarray(y * bytesPerRow, y * bytesPerRow + width * 4), y * width * 4);
      }
      staging.destroy();
      return { width, height, data: toBase64(rgba) };
    }
    readPixels = () => readBack((staging, bytesPerRow) => {
      const encoder = device.createCommandEncoder();
      encoder.copyTextureToBuffer({ texture: target }, { buffer: staging, bytesPerRow }, [width, height]);
      device.queue.submit([encoder.finish()]);
    });
    // A frame drawn now, read from the canvas's own texture as handed to the compositor.
    readCanvas = () => readBack((staging, bytesPerRow) => draw((encoder, shown) => {
      encoder.copyTextureToBuffer({ texture: shown }, { buffer: staging, bytesPerRow }, [width, height]);
    }));

    draw();
    await device.queue.onSubmittedWorkDone();
    timings.firstFrame = performance.now();
    if (!settled) { settled = true; show("", false); resolveReady(); }
  }

  start().catch((e) => fail(e && e.message ? e.message : String(e)));
})();
