# adhesion_kernel (issue 5): both adhesion kernels against their closed
# forms (spec microsph.md 3); no run
measure adhesion_kernel kernels "$out/adhesion_kernel" && plot adhesion_kernel
