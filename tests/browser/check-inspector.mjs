#!/usr/bin/env node
// Checks the live-inspection page in a real headless Chromium, against a bot started with
// `--inspect`:
//
//   node tests/browser/check-inspector.mjs --url http://127.0.0.1:PORT/ \
//     --skill SKILL --finished SKILL --screenshot OUT.png
//
// It checks that the page connects, draws the graph, logs a finished skill, selects a skill
// and its closure, and shows the inventory; then writes a screenshot and prints one JSON line
// {"ok":true,"nodes":N,"closure":M,"screenshot":PATH}. On a failure it prints why, saves
// OUT-failed.png and exits 1. CHROMIUM names the browser (default /usr/bin/chromium).

import fs from 'node:fs';
import path from 'node:path';
import { parseArgs } from 'node:util';
import { chromium } from 'playwright-core';

const USAGE = 'usage: node tests/browser/check-inspector.mjs --url URL --skill SKILL --finished SKILL --screenshot OUT.png [--finished-timeout SECONDS]';

let options;
try {
  ({ values: options } = parseArgs({
    options: {
      url: { type: 'string' },
      skill: { type: 'string' },
      finished: { type: 'string' },
      screenshot: { type: 'string' },
      'finished-timeout': { type: 'string', default: '60' },
      help: { type: 'boolean', short: 'h' },
    },
  }));
} catch (err) {
  console.error(`check-inspector: ${err.message}\n${USAGE}`);
  process.exit(2);
}
if (options.help) {
  console.log(USAGE);
  process.exit(0);
}
for (const name of ['url', 'skill', 'finished', 'screenshot']) {
  if (!options[name]) {
    console.error(`check-inspector: --${name} is missing\n${USAGE}`);
    process.exit(2);
  }
}

const pageUrl = new URL(options.url);
const skill = options.skill;
const finished = options.finished;
const screenshot = path.resolve(options.screenshot);
const failedScreenshot = screenshot.endsWith('.png') ? screenshot.slice(0, -4) + '-failed.png' : screenshot + '-failed.png';
const finishedTimeout = Number(options['finished-timeout']) * 1000;
const executablePath = process.env.CHROMIUM || '/usr/bin/chromium';

class CheckFailure extends Error {}
const fail = (message) => {
  throw new CheckFailure(message);
};

// What the page itself got wrong, gathered while it runs.
const pageErrors = [];
const inspectorErrors = [];
const badResponses = [];
// The last inventory and plan events this page was sent, read off its WebSocket.
let lastInventory = null;
let lastPlan = null;
let framesSeen = 0;

// A guard over the whole run, so a hung browser cannot hang the caller.
const deadline = setTimeout(() => {
  console.error('check-inspector: FAIL: the check took longer than 240 s');
  console.log(JSON.stringify({ ok: false, error: 'the check took longer than 240 s' }));
  process.exit(1);
}, 240_000);
deadline.unref();

function closureOf(graph, from) {
  const out = new Map();
  for (const edge of graph.edges || []) {
    if (!out.has(edge.from)) out.set(edge.from, []);
    out.get(edge.from).push(edge.to);
  }
  const seen = new Set();
  const stack = [...(out.get(from) || [])];
  while (stack.length) {
    const next = stack.pop();
    if (seen.has(next)) continue;
    seen.add(next);
    stack.push(...(out.get(next) || []));
  }
  seen.delete(from);
  return seen;
}

async function fetchGraph() {
  const graphUrl = new URL('graph.json', pageUrl);
  const token = pageUrl.searchParams.get('token');
  if (token) graphUrl.searchParams.set('token', token);
  let response;
  try {
    response = await fetch(graphUrl);
  } catch (err) {
    fail(`cannot fetch ${graphUrl}: ${err.message}`);
  }
  if (!response.ok) fail(`GET ${graphUrl} answered ${response.status}: ${(await response.text()).trim()}`);
  const graph = await response.json();
  if (!Array.isArray(graph.skills) || !Array.isArray(graph.edges)) fail(`${graphUrl} is not a graph (no skills and edges arrays)`);
  return graph;
}

// Polls `probe` until it returns a truthy value or `ms` pass; returns the last value.
async function poll(probe, ms, every = 200) {
  const until = Date.now() + ms;
  let value;
  for (;;) {
    value = await probe();
    if (value || Date.now() >= until) return value;
    await new Promise((resolve) => setTimeout(resolve, every));
  }
}

const sameList = (a, b) => a.length === b.length && a.every((x, i) => x === b[i]);

let browser;
let page;
let result;
try {
  try {
    browser = await chromium.launch({
      executablePath,
      args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
        '--disable-background-networking', '--disable-component-update', '--disable-sync'],
      timeout: 60_000,
    });
  } catch (err) {
    fail(`cannot launch Chromium at ${executablePath} (set CHROMIUM to another): ${err.message.split('\n')[0]}`);
  }
  const context = await browser.newContext({ viewport: { width: 1400, height: 900 } });
  page = await context.newPage();
  page.on('pageerror', (err) => pageErrors.push(err.stack || err.message || String(err)));
  page.on('console', (message) => {
    if (message.type() === 'error' && message.text().startsWith('[inspector]')) inspectorErrors.push(message.text());
  });
  page.on('response', (response) => {
    const url = new URL(response.url());
    if (url.origin === pageUrl.origin && response.status() >= 400) badResponses.push(`${response.status()} ${url.pathname}`);
  });
  page.on('requestfailed', (request) => {
    const url = new URL(request.url());
    if (url.origin === pageUrl.origin && !url.pathname.endsWith('/events')) badResponses.push(`failed ${url.pathname}: ${request.failure()?.errorText}`);
  });
  page.on('websocket', (socket) => {
    if (!new URL(socket.url()).pathname.endsWith('/events')) return;
    socket.on('framereceived', (frame) => {
      framesSeen += 1;
      let event;
      try {
        event = JSON.parse(typeof frame.payload === 'string' ? frame.payload : frame.payload.toString('utf8'));
      } catch {
        return;
      }
      if (event && event.type === 'inventory') lastInventory = event.items || {};
      if (event && event.type === 'plan') lastPlan = event;
    });
  });

  const response = await page.goto(pageUrl.href, { waitUntil: 'load', timeout: 30_000 }).catch((err) => fail(`cannot open ${pageUrl}: ${err.message.split('\n')[0]}`));
  if (!response || !response.ok()) fail(`GET ${pageUrl} answered ${response ? response.status() : 'nothing'}`);

  // (a) The page is connected to /events.
  const connected = await page
    .waitForFunction(() => {
      const status = document.querySelector('#status');
      if (!status) return false;
      const text = status.textContent.replace(/\s+/g, ' ');
      return status.dataset.connection === 'connected' && /(^|[^a-z])connected/i.test(text) && !/disconnected/i.test(text);
    }, null, { timeout: 15_000 })
    .then(() => true, () => false);
  if (!connected) {
    const text = await page.locator('#status').innerText().catch(() => '(no #status)');
    fail(`the status never said connected within 15 s; it says: ${text.replace(/\s+/g, ' ').trim()}`);
  }

  const graph = await fetchGraph();
  const skillNames = new Set(graph.skills.map((s) => s.name));
  if (!skillNames.has(skill)) fail(`--skill ${skill} is not a skill of ${new URL('graph.json', pageUrl)}`);
  const expectedClosure = closureOf(graph, skill);

  // (b) The graph is drawn: all its skills, the asked-for one among them.
  const drawn = await page
    .waitForFunction(() => document.querySelectorAll('#graph g.node').length > 10, null, { timeout: 20_000 })
    .then(() => true, () => false);
  const nodes = await page.locator('#graph g.node').count();
  if (!drawn) fail(`the graph was not drawn: ${nodes} #graph g.node within 20 s (graph.json has ${skillNames.size} skills)`);
  if (nodes !== skillNames.size) fail(`the graph shows ${nodes} nodes, graph.json has ${skillNames.size} skills`);
  const matching = await page.evaluate((name) => [...document.querySelectorAll('#graph g.node')].filter((g) => g.dataset.skill === name).length, skill);
  if (matching !== 1) fail(`expected one #graph g.node with data-skill="${skill}", found ${matching}`);

  // (c) A finished skill is in the log.
  const logged = await page
    .waitForFunction((name) => {
      const escaped = name.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
      const word = new RegExp('(^|[^A-Za-z0-9_])' + escaped + '($|[^A-Za-z0-9_])');
      const text = (entry) => [...entry.children].map((child) => child.textContent).join(' ') || entry.textContent;
      return [...document.querySelectorAll('#log .event[data-type="skill_finished"]')].some((entry) => word.test(text(entry)));
    }, finished, { timeout: finishedTimeout, polling: 250 })
    .then(() => true, () => false);
  if (!logged) {
    const seen = await page.evaluate(() => [...document.querySelectorAll('#log .event')].slice(0, 8).map((e) => [...e.children].map((c) => c.textContent).join(' ').replace(/\s+/g, ' ').trim()));
    fail(`no #log .event[data-type="skill_finished"] naming ${finished} within ${finishedTimeout / 1000} s (${framesSeen} WebSocket messages; latest entries: ${JSON.stringify(seen)})`);
  }

  // (d) Selecting the skill shows it and its closure.
  const node = page.locator(`#graph g.node[data-skill=${JSON.stringify(skill)}]`);
  await node.click({ timeout: 10_000 }).catch((err) => fail(`cannot click the node of ${skill}: ${err.message.split('\n')[0]}`));
  const shown = await page
    .waitForFunction((name) => document.querySelector('#selected-name')?.textContent === name, skill, { timeout: 5_000 })
    .then(() => true, () => false);
  if (!shown) {
    const text = await page.locator('#selected-name').textContent().catch(() => '(no #selected-name)');
    fail(`after clicking ${skill}, #selected-name says ${JSON.stringify(text)}`);
  }
  const selection = await page.evaluate((name) => {
    const all = [...document.querySelectorAll('#graph g.node')];
    return {
      selectedClass: all.filter((g) => g.dataset.skill === name).every((g) => g.classList.contains('selected')),
      selected: all.filter((g) => g.classList.contains('selected')).map((g) => g.dataset.skill),
      inClosure: all.filter((g) => g.classList.contains('in-closure')).map((g) => g.dataset.skill),
      listed: [...document.querySelectorAll('#closure li')].map((li) => li.textContent.trim()),
      runButton: !!document.querySelector('#run-selected'),
    };
  }, skill);
  if (!selection.selectedClass) fail(`the node of ${skill} lacks the class "selected"`);
  if (!sameList(selection.selected, [skill])) fail(`expected only ${skill} to be selected, these are: ${selection.selected.join(', ')}`);
  if (selection.inClosure.length !== expectedClosure.size) {
    const got = new Set(selection.inClosure);
    const missing = [...expectedClosure].filter((n) => !got.has(n));
    const extra = selection.inClosure.filter((n) => !expectedClosure.has(n));
    fail(`${skill} has ${expectedClosure.size} skills in its closure, ${selection.inClosure.length} nodes have the class in-closure`
      + (missing.length ? `; missing: ${missing.join(', ')}` : '') + (extra.length ? `; not in the closure: ${extra.join(', ')}` : ''));
  }
  const extra = selection.inClosure.filter((n) => !expectedClosure.has(n));
  if (extra.length) fail(`nodes marked in-closure that ${skill} does not depend on: ${extra.join(', ')}`);
  if (expectedClosure.size >= 1 && selection.listed.length < 1) fail(`${skill} has dependencies but #closure lists none`);
  if (selection.listed.length !== expectedClosure.size) fail(`#closure lists ${selection.listed.length} skills, the closure of ${skill} has ${expectedClosure.size}`);
  if (!selection.runButton) fail('there is no #run-selected button');

  // (e) The inventory shows what the last inventory event held.
  if (lastInventory && Object.keys(lastInventory).length) {
    let shownItems = [];
    const matched = await poll(async () => {
      shownItems = await page.evaluate(() => [...document.querySelectorAll('#inventory li[data-item]')].map((li) => li.dataset.item));
      const expected = Object.keys(lastInventory).sort();
      return sameList([...shownItems].sort(), expected);
    }, 5_000);
    if (!matched) {
      fail(`the last inventory event held ${Object.keys(lastInventory).length} kinds (${Object.keys(lastInventory).slice(0, 6).join(', ')}…), #inventory shows ${shownItems.length} (${shownItems.slice(0, 6).join(', ')})`);
    }
  } else {
    console.error('check-inspector: no inventory event with items was seen; the inventory check is skipped');
  }

  // The plan, when there was one, lists its steps in order.
  if (lastPlan && Array.isArray(lastPlan.steps)) {
    let shownSteps = [];
    const matched = await poll(async () => {
      shownSteps = await page.evaluate(() => [...document.querySelectorAll('#plan li[data-skill]')].map((li) => li.dataset.skill));
      return sameList(shownSteps, lastPlan.steps.map((s) => s.skill));
    }, 5_000);
    if (!matched) fail(`the last plan had steps ${lastPlan.steps.map((s) => s.skill).join(', ')}; #plan shows ${shownSteps.join(', ') || 'none'}`);
  }

  if (badResponses.length) fail(`the page's requests failed: ${badResponses.join('; ')}`);
  if (pageErrors.length) fail(`the page threw: ${pageErrors.join(' | ')}`);
  if (inspectorErrors.length) fail(`the page reported errors: ${inspectorErrors.join(' | ')}`);

  fs.mkdirSync(path.dirname(screenshot), { recursive: true });
  await page.screenshot({ path: screenshot, fullPage: true });
  result = { ok: true, nodes, closure: expectedClosure.size, screenshot };
} catch (err) {
  const reason = err instanceof CheckFailure ? err.message : `unexpected error: ${err.stack || err}`;
  console.error(`check-inspector: FAIL: ${reason}`);
  if (pageErrors.length && !reason.includes('the page threw')) console.error(`check-inspector: the page also threw: ${pageErrors.join(' | ')}`);
  if (page) {
    try {
      fs.mkdirSync(path.dirname(failedScreenshot), { recursive: true });
      await page.screenshot({ path: failedScreenshot, fullPage: true, timeout: 10_000 });
      console.error(`check-inspector: screenshot of the failure: ${failedScreenshot}`);
    } catch (shotErr) {
      console.error(`check-inspector: no screenshot of the failure either: ${shotErr.message.split('\n')[0]}`);
    }
  }
  console.log(JSON.stringify({ ok: false, error: reason }));
  result = null;
} finally {
  if (browser) await browser.close().catch(() => {});
}

if (!result) process.exit(1);
console.log(JSON.stringify(result));
process.exit(0);
