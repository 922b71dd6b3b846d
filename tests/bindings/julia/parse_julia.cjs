// SPDX-License-Identifier: MIT
// Parses Julia files with the tree-sitter Julia grammar (web-tree-sitter,
// WebAssembly) and exits 1, naming line and column, on any syntax error.
// Usage: node parse_julia.cjs NODE_MODULES FILE.jl...
const path = require("path");
const modules = process.argv[2];
const { Parser, Language } = require("module").createRequire(path.join(path.resolve(modules), "index.js"))("web-tree-sitter");
(async () => {
  await Parser.init();
  const julia = await Language.load(path.join(modules, "tree-sitter-julia", "tree-sitter-julia.wasm"));
  const parser = new Parser();
  parser.setLanguage(julia);
  let bad = 0;
  for (const file of process.argv.slice(3)) {
    const text = require("fs").readFileSync(file, "utf8");
    const tree = parser.parse(text);
    const errors = [];
    const walk = (n) => {
      if (n.type === "ERROR" || n.isMissing) errors.push(n);
      for (let i = 0; i < n.childCount; ++i) walk(n.child(i));
    };
    walk(tree.rootNode);
    for (const e of errors.slice(0, 20))
      console.log(`${file}:${e.startPosition.row + 1}:${e.startPosition.column + 1}: syntax error` +
                  (e.isMissing ? ` (missing ${e.type})` : `: '${text.slice(e.startIndex, e.endIndex).split("\n")[0].slice(0, 60)}'`));
    console.log(`${file}: ${tree.rootNode.descendantCount} nodes, ${errors.length} syntax errors`);
    bad += errors.length;
  }
  process.exit(bad ? 1 : 0);
})().catch((e) => { console.error(e); process.exit(2); });
