#!/usr/bin/env node
// llama.cpp (node-llama-cpp 3.21.1, its prebuilt CPU binaries) serving one GGUF file over
// OpenAI's chat-completions API, so that odyssey's agent talks to a real model over HTTP
// exactly as it would to Ollama or vLLM. The reference runtime for the tests.
//
//   [LLAMA_THREADS=N] node llama-server.mjs MODEL.gguf [REQUESTS.jsonl]
//
// POST /v1/chat/completions takes `messages`, `max_tokens` (256 by default) and `temperature`
// (0, greedy, by default: the tests want the same answer each time); the model's own chat
// template (from the GGUF) formats the conversation. One request runs at a time. Each
// request and its answer, with token counts and seconds, are appended to REQUESTS.jsonl when
// given. Prints `listening on PORT` once the model is loaded; exits when stdin ends.
import fs from "node:fs";
import http from "node:http";
import { getLlama, LlamaChatSession } from "node-llama-cpp";

const [modelPath, logPath] = process.argv.slice(2);
if (!modelPath) {
  console.error("usage: node llama-server.mjs MODEL.gguf [REQUESTS.jsonl]");
  process.exit(2);
}

// The CPU build: the tests' machines have no GPU, and probing for one costs seconds.
const llama = await getLlama({ gpu: false, build: "never" });
const model = await llama.loadModel({ modelPath });
// As many threads as cores (or LLAMA_THREADS): more (node-llama-cpp's default here is twice
// that) make llama.cpp's threads wait on each other, measured 47 times slower on 2 cores. The
// e2e tests ask for 1, leaving the other core to the tests running beside it.
const context = await model.createContext({
  contextSize: Math.min(8192, model.trainContextSize),
  threads: Number(process.env.LLAMA_THREADS) || llama.cpuMathCores,
});
const name = modelPath.split("/").pop();

// The chat history node-llama-cpp's session takes, from OpenAI's messages; the last user
// message is the prompt.
function conversation(messages) {
  const history = [];
  let prompt = "";
  messages.forEach((message, index) => {
    const text = String(message.content ?? "");
    if (index === messages.length - 1 && message.role === "user") prompt = text;
    else if (message.role === "system") history.push({ type: "system", text });
    else if (message.role === "assistant") history.push({ type: "model", response: [text] });
    else history.push({ type: "user", text });
  });
  return { history, prompt };
}

async function complete(body) {
  const { history, prompt } = conversation(body.messages ?? []);
  const sequence = context.getSequence();
  try {
    const session = new LlamaChatSession({ contextSequence: sequence, autoDisposeSequence: false });
    session.setChatHistory(history);
    const started = performance.now();
    const before = sequence.tokenMeter.getState();
    const content = await session.prompt(prompt, {
      maxTokens: body.max_tokens ?? 256,
      temperature: body.temperature ?? 0,
    });
    const used = sequence.tokenMeter.diff(before);
    return {
      content,
      usage: { prompt_tokens: used.usedInputTokens, completion_tokens: used.usedOutputTokens },
      seconds: (performance.now() - started) / 1000,
    };
  } finally {
    // Awaited: the context takes the sequence back asynchronously, and the next request,
    // let in as soon as this one returns, would otherwise find none left ("No sequences left").
    await sequence.dispose();
  }
}

let queue = Promise.resolve();
const server = http.createServer((request, response) => {
  let raw = "";
  request.on("data", (chunk) => (raw += chunk));
  request.on("end", () => {
    const reply = (status, value) => {
      response.writeHead(status, { "content-type": "application/json" });
      response.end(JSON.stringify(value));
    };
    if (request.method !== "POST" || !request.url.endsWith("/chat/completions")) {
      return reply(404, { error: { message: `no ${request.method} ${request.url} here` } });
    }
    let body;
    try {
      body = JSON.parse(raw);
    } catch (err) {
      return reply(400, { error: { message: `not JSON: ${err.message}` } });
    }
    queue = queue.then(async () => {
      try {
        const { content, usage, seconds } = await complete(body);
        if (logPath) {
          fs.appendFileSync(logPath, JSON.stringify({ messages: body.messages, content, usage, seconds }) + "\n");
        }
        reply(200, {
          id: `chatcmpl-${Date.now()}`,
          object: "chat.completion",
          created: Math.floor(Date.now() / 1000),
          model: body.model ?? name,
          choices: [{ index: 0, message: { role: "assistant", content }, finish_reason: "stop" }],
          usage: { ...usage, total_tokens: usage.prompt_tokens + usage.completion_tokens },
        });
      } catch (err) {
        reply(500, { error: { message: String(err?.message ?? err) } });
      }
    });
  });
});

server.listen(0, "127.0.0.1", () => console.log(`listening on ${server.address().port}`));
process.stdin.on("end", () => process.exit(0));
process.stdin.resume();
