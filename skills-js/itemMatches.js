skill({
  category: "primitive",
  description: "Whether an item name matches a pattern: a name (\"stick\"), a glob with * " +
    "(\"*_planks\") or a list of either. The same patterns skills declare in requires.",
});
function itemMatches(pattern, name) {
  const globs = Array.isArray(pattern) ? pattern : [pattern];
  return globs.some((glob) => {
    const parts = glob.split("*");
    if (parts.length === 1) return glob === name;
    let rest = name;
    if (!rest.startsWith(parts[0])) return false;
    rest = rest.slice(parts[0].length);
    for (const part of parts.slice(1, -1)) {
      const at = rest.indexOf(part);
      if (at < 0) return false;
      rest = rest.slice(at + part.length);
    }
    return rest.endsWith(parts[parts.length - 1]);
  });
}
