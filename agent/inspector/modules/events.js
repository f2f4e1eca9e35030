// What each event from the bot does to the page; every event is then logged.

import { state } from './state.js';
import { $, h } from './dom.js';
import { short } from './format.js';
import { summarize } from './summary.js';
import { renderPlan, planStarted, planEnded, showAgent, iterationTag } from './plan.js';
import { eventTime, markStarted, markEnded } from './running.js';
import { renderInventory } from './inventory.js';
import { loadGraph, graphLoading } from './graph-loading.js';
import { logEvent } from './log.js';
import { showBots } from './controls.js';

// The bot replays its latest events to each viewer that connects, so a page that reconnects
// gets some it has seen: those (the same seq at the same time) are applied again, to rebuild
// what is running, but not logged twice. A restarted bot counts seq from 1 at other times.
const seen = new Map();
function seenBefore(event) {
  if (typeof event.seq !== 'number' || event.seq <= 0) return false;
  if (seen.get(event.seq) === event.time) return true;
  seen.set(event.seq, event.time);
  if (seen.size > 4096) seen.delete(seen.keys().next().value);
  return false;
}

export function onEvent(event) {
  const replayed = seenBefore(event);
  if (!replayed) {
    state.events += 1;
    $('event-count').textContent = String(state.events);
  }
  const summary = summarize(event);
  switch (event.type) {
    case 'hello':
      state.hello = event;
      $('mode').textContent = event.mode || '–';
      $('username').textContent = event.username || '–';
      showBots(event.bots, event.username);
      $('server').textContent = event.server || '–';
      if (typeof event.skills === 'number' && !state.model) $('skill-count').textContent = String(event.skills);
      state.commands = Array.isArray(event.commands) ? event.commands : null;
      // Commands this mode does not take stay clickable (the bot says why in its reply), but look it.
      for (const id of ['stop', 'reload', 'run-selected']) {
        const command = id === 'run-selected' ? 'run' : id;
        $(id).classList.toggle('unsupported', !!state.commands && !state.commands.includes(command));
      }
      // A bot whose skills are loaded now, where the graph could not be had before.
      if (state.model ? typeof event.skills === 'number' && event.skills > 0 && event.skills !== state.model.byName.size : !graphLoading) loadGraph();
      break;
    case 'plan':
      renderPlan(event);
      break;
    case 'skill_started':
      markStarted(event.skill, eventTime(event));
      planStarted(event.skill);
      break;
    case 'skill_finished':
      markEnded(event.skill, 'finished', eventTime(event));
      planEnded(event.skill, true);
      break;
    case 'skill_failed':
      markEnded(event.skill, 'failed', eventTime(event));
      planEnded(event.skill, false);
      break;
    case 'inventory':
      state.previousInventory = state.inventory;
      state.inventory = event.items && typeof event.items === 'object' ? event.items : {};
      renderInventory();
      break;
    case 'task':
      showAgent('agent-task', [iterationTag(event), h('span', { text: String(event.task || '') }),
        event.skill ? h('span', { class: 'muted', text: ' · skill ' + event.skill }) : null]);
      break;
    case 'choice': {
      const candidates = Array.isArray(event.candidates) ? event.candidates.slice(0, 4) : [];
      showAgent('agent-choice', [iterationTag(event), h('b', { text: String(event.skill || '') }),
        Array.isArray(event.args) && event.args.length ? h('span', { class: 'mono', text: ' ' + short(event.args, 60) }) : null,
        event.chosen_by ? h('span', { class: 'muted', text: ' by ' + event.chosen_by }) : null,
        candidates.length ? h('div', { class: 'candidates muted' }, candidates.map((c) =>
          h('span', { text: (c.name || c.skill) + (typeof c.score === 'number' ? ' ' + c.score.toFixed(2) : '') }))) : null]);
      break;
    }
    case 'verdict':
      showAgent('agent-verdict', [iterationTag(event),
        h('span', { class: event.success ? 'good' : 'bad', text: event.success ? 'success' : 'failure' }),
        event.critique ? h('div', { class: 'critique', text: String(event.critique) }) : null]);
      break;
    case 'run_ended':
      showAgent('agent-run', [h('span', { class: event.goal_met ? 'good' : 'bad', text: event.goal_met ? 'goal met' : 'goal not met' }),
        h('span', { class: 'muted', text: ' · ' + summary.text.split(' · ').slice(1).join(' · ') })]);
      break;
    case 'reload':
      if (event.outcome === 'reloaded' && !replayed) loadGraph();
      break;
    default:
      break;
  }
  if (!replayed) logEvent(event, summary);
}
