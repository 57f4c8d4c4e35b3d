packages:
  - "packages/*"
  - "apps/*"
onlyBuiltDependencies:
  - esbuild
ignoredBuiltDependencies:
  - "@scarf/scarf"
