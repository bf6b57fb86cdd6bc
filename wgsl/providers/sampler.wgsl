// Linear filter, clamp-to-edge, no mipmaps (as the original framework).
@group(2) @binding(BINDING) var sLinear: sampler;
