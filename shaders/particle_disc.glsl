//VTK::Color::Impl
// Splat code for vtkPointGaussianMapper (inserted into its fragment shader after the
// colour is computed): a solid disc of the particle's true radius with a dark rim
// about 1.5 pixels wide, so that a particle stays visible on a field of its own colour.
// offsetVCVSOutput is the offset from the disc centre in units of the radius.
  float r = length(offsetVCVSOutput.xy);
  if (r > 1.0) { discard; }
  // Pixels per radius unit, so the rim and the antialiased edge keep a constant width on screen.
  float w = max(fwidth(r), 1e-4);
  // Small discs keep at least their inner half in colour.
  float rim = smoothstep(max(1.0 - 2.5 * w, 0.5), max(1.0 - 1.5 * w, 0.6), r);
  vec3 rimColor = vec3(0.08, 0.08, 0.09);
  ambientColor = mix(ambientColor, rimColor, rim);
  diffuseColor = mix(diffuseColor, rimColor, rim);
  opacity *= 1.0 - smoothstep(1.0 - w, 1.0, r);
