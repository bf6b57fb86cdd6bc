// The Tint gate's page (a4wgpu/web/tint.py): compiles a batch of WGSL modules with the
// browser's WebGPU (Chromium: Tint, then Dawn's validation) and builds their pipelines.
// a4wgpuCompile(modules) -> [{name, messages: [{type, line, column, text}], errors: [text]}]
// where messages are getCompilationInfo()'s (error, warning, info) and errors are validation
// errors of the module or its pipelines.
"use strict";

window.a4wgpuCompile = async (modules) => {
  if (!navigator.gpu) throw new Error("this browser has no WebGPU (navigator.gpu is missing)");
  const adapter = await navigator.gpu.requestAdapter();
  if (!adapter) throw new Error("requestAdapter() returned null (start Chromium with --enable-unsafe-webgpu)");
  const device = await adapter.requestDevice();
  const stray = [];
  device.addEventListener("uncapturederror", (e) => stray.push(e.error.message));

  const compiled = modules.map((m) => {
    device.pushErrorScope("validation");
    const module = device.createShaderModule({ label: m.name, code: m.code });
    return { m, module, scope: device.popErrorScope(), info: module.getCompilationInfo() };
  });

  const results = [];
  for (const { m, module, scope, info } of compiled) {
    const messages = (await info).messages.map((x) => ({
      type: x.type, line: x.lineNum, column: x.linePos, text: x.message,
    }));
    const errors = [];
    const scoped = await scope;
    const failed = messages.some((x) => x.type === "error");
    if (scoped && !failed) errors.push(scoped.message);  // else it repeats the messages
    if (!failed && !scoped) {
      const pipelines = [];
      if (m.render) {
        pipelines.push(device.createRenderPipelineAsync({
          label: m.name,
          layout: "auto",
          vertex: {
            module, entryPoint: "vs_main",
            buffers: m.render.map((a, i) => ({
              arrayStride: a.stride, attributes: [{ format: a.format, offset: 0, shaderLocation: i }],
            })),
          },
          primitive: { topology: "triangle-list", frontFace: "ccw", cullMode: "back" },
          depthStencil: m.depth ? { format: "depth32float", depthWriteEnabled: true, depthCompare: "less-equal" } : undefined,
          fragment: { module, entryPoint: "fs_main", targets: [{ format: "rgba8unorm" }] },
        }));
      }
      for (const entryPoint of m.compute) {
        pipelines.push(device.createComputePipelineAsync({
          label: `${m.name} ${entryPoint}`, layout: "auto", compute: { module, entryPoint },
        }));
      }
      for (const result of await Promise.allSettled(pipelines)) {
        if (result.status === "rejected") errors.push(result.reason.message);
      }
    }
    results.push({ name: m.name, messages, errors });
  }
  await device.queue.onSubmittedWorkDone();
  if (stray.length) results.push({ name: "(device)", messages: [], errors: stray });
  device.destroy();
  return results;
};
