#!/usr/bin/env node
// A scripted OpenAI-compatible chat-completions endpoint for the agent's end-to-end tests:
// canned answers instead of a model, chosen by what the request says.
//
//   node scripted-llm.js SCRIPT.json REQUESTS.jsonl
//
// SCRIPT.json is a list of rules, tried in order for each POST /v1/chat/completions:
//   { "when": ["text", ...],  // every text must appear in the request's messages (optional)
//     "reply": "...",         // the assistant message's content
//     "status": 200,          // anything else is answered with that HTTP status and `reply` as body
//     "delay_ms": 0,          // wait this long first (longer than the client's limit: a timeout)
//     "times": 1 }            // used this many times, then skipped (optional: for ever)
// A request no rule matches gets HTTP 400. Every request is appended to REQUESTS.jsonl with
// the rule that answered it. Prints `listening on PORT` once it is ready; exits when stdin ends.

"use strict";
const fs = require("fs");
const http = require("http");

const [scriptPath, logPath] = process.argv.slice(2);
if (!scriptPath || !logPath) {
  console.error("usage: scripted-llm.js SCRIPT.json REQUESTS.jsonl");
  process.exit(2);
}
const rules = JSON.parse(fs.readFileSync(scriptPath, "utf8"));
const used = rules.map(() => 0);

function pick(text) {
  return rules.findIndex((rule, i) =>
    (rule.times === undefined || used[i] < rule.times) && (rule.when || []).every((needle) => text.includes(needle)));
}

const server = http.createServer((request, response) => {
  let body = "";
  request.on("data", (chunk) => (body += chunk));
  request.on("end", () => {
    let messages = [];
    try {
      messages = JSON.parse(body).messages || [];
    } catch (err) {
      response.writeHead(400).end(`not JSON: ${err.message}`);
      return;
    }
    const text = messages.map((message) => message.content).join("\n");
    const index = request.url === "/v1/chat/completions" ? pick(text) : -1;
    fs.appendFileSync(logPath, JSON.stringify({ rule: index, messages }) + "\n");
    if (index < 0) {
      response.writeHead(400).end("no rule of the script matches this request");
      return;
    }
    used[index] += 1;
    const rule = rules[index];
    setTimeout(() => {
      if ((rule.status || 200) !== 200) {
        response.writeHead(rule.status).end(rule.reply || "");
        return;
      }
      const completion = { id: `scripted-${index}`, object: "chat.completion", model: "scripted",
        choices: [{ index: 0, finish_reason: "stop", message: { role: "assistant", content: rule.reply } }] };
      response.writeHead(200, { "content-type": "application/json" }).end(JSON.stringify(completion));
    }, rule.delay_ms || 0);
  });
});

server.listen(0, "127.0.0.1", () => console.log(`listening on ${server.address().port}`));
process.stdin.on("end", () => process.exit(0));
process.stdin.resume();
