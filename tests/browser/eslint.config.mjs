// ESLint for the JavaScript odyssey ships and tests with: the engine's side of `bot`, the
// inspection page, the test server, the scripted LLM endpoint and this browser test. Run by
// scripts/lint-js (from the repository root, so the patterns are relative to it). The skill
// library (skills-js/) is left out: skills run in the engine's scope, whose globals (bot,
// the other skills) a linter cannot know; `odyssey check` is their checker.
import js from "@eslint/js";
import globals from "globals";

export default [
  { ignores: ["**/node_modules/**", "skills-js/**", "target/**", "models/**", "tests/fixtures/**"] },
  js.configs.recommended,
  {
    files: ["engine/js/**/*.js"],
    languageOptions: {
      sourceType: "module",
      // The language's own, deno_core's queueMicrotask, and what the bootstrap defines for
      // skills (timers, console), which other modules use at run time.
      globals: {
        ...globals.es2021,
        queueMicrotask: "readonly",
        setTimeout: "readonly",
        clearTimeout: "readonly",
        setInterval: "readonly",
        clearInterval: "readonly",
        console: "readonly",
      },
    },
  },
  {
    // The entry module's first lines, which the engine writes from its capability list
    // (engine/src/ops/mod.rs), define these before bootstrap.js.
    files: ["engine/js/bootstrap.js"],
    languageOptions: { globals: { capabilities: "readonly", builtOnThem: "readonly" } },
  },
  {
    // The page's ES modules (app.js and agent/inspector/modules/), run by the browser as they are.
    files: ["agent/inspector/**/*.js"],
    languageOptions: { sourceType: "module", globals: { ...globals.browser } },
  },
  {
    files: ["tests/server/**/*.js", "tests/llm/**/*.js"],
    languageOptions: { sourceType: "commonjs", globals: { ...globals.node } },
  },
  {
    files: ["tests/llm/**/*.mjs"],
    languageOptions: { sourceType: "module", globals: { ...globals.node } },
  },
  {
    // Node, and functions it hands to the page to run there.
    files: ["tests/browser/**/*.mjs"],
    languageOptions: { sourceType: "module", globals: { ...globals.node, ...globals.browser } },
  },
  {
    rules: {
      // An unused argument documents a callback's shape; unused variables are still errors.
      "no-unused-vars": ["error", { args: "none", caughtErrors: "none" }],
    },
  },
];
