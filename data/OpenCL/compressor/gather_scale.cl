// Reconstruction (thesis 6.3.3.4): copies blocks of cached entry data into the reconstruct
// region, multiplied by each token's scaling coefficient and, with the rotating and mirroring
// modifiers, in each token's variant. Reference: CpuBackend::Gather.

// Job j copies `samples` x `channels` values from source[sourceOffset[j] + t * channels + channel]
// (channels fastest, packed) to target[targetOffset[j] + sample * targetStride + channel], times
// factor[j]; t = sample, or sampleMap[variant[j] * samples + sample] when useMap.
__kernel void GatherScale(__global const float* source, __global const uint* sourceOffset, __global const float* factor,
                          __global float* target, __global const uint* targetOffset, const uint jobCount,
                          const uint samples, const uint channels, const uint targetStride,
                          __global const uint* sampleMap, __global const uint* variant, const uint useMap) {
  const size_t gid = get_global_id(0);
  const uint perJob = samples * channels;
  if (gid >= (size_t)jobCount * perJob) return;
  const uint job = (uint)(gid / perJob);
  const uint i = (uint)(gid % perJob);
  const uint sample = i / channels;
  const uint channel = i % channels;
  const uint from = useMap ? sampleMap[variant[job] * samples + sample] * channels + channel : i;
  target[targetOffset[job] + sample * targetStride + channel] = factor[job] * source[sourceOffset[job] + from];
}
