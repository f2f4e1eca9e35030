// Fetching graph.json, again until it comes: a bot may serve the page before its skills are
// loaded.

import { REQUEST_QUERY } from './token.js';
import { state } from './state.js';
import { $, h } from './dom.js';
import { setModel } from './graph.js';
import { note } from './log.js';

const GRAPH_RETRY_MS = 3000;

let graphRequest = 0;
let graphRetry = null;
export let graphLoading = false;

export async function loadGraph() {
  const mine = ++graphRequest;
  clearTimeout(graphRetry);
  graphLoading = true;
  try {
    const response = await fetch(new URL('graph.json' + REQUEST_QUERY, location.href), { cache: 'no-store' });
    if (!response.ok) throw new Error('HTTP ' + response.status + ' ' + (await response.text()).trim());
    const json = await response.json();
    if (mine !== graphRequest) return;
    setModel(json);
  } catch (err) {
    if (mine !== graphRequest) return;
    if (!state.model) {
      $('graph').replaceChildren(h('div', { class: 'placeholder' }, 'The skill graph is not available yet (' + (err.message || err) + '); trying again…'));
    }
    note('warn', 'graph.json: ' + (err.message || err));
    graphRetry = setTimeout(loadGraph, GRAPH_RETRY_MS);
  } finally {
    if (mine === graphRequest) graphLoading = false;
  }
}
