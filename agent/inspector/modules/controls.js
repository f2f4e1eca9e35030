// The header's Stop and Reload and the selected skill's Run: commands to the bot over the socket;
// and the bot picker, when the process serves several bots.

import { state } from './state.js';
import { pageFor } from './token.js';
import { $ } from './dom.js';
import { send } from './connection.js';
import { note } from './log.js';

/** Shows the picker when `bots` has more than one name, `current` chosen; choosing opens its page. */
export function showBots(bots, current) {
  const picker = $('bot-picker');
  const several = Array.isArray(bots) && bots.length > 1;
  $('bots').hidden = !several;
  if (!several) return;
  picker.replaceChildren(...bots.map((name) => {
    const option = document.createElement('option');
    option.value = option.textContent = String(name);
    option.selected = name === current;
    return option;
  }));
}

export function setupControls() {
  $('bot-picker').addEventListener('change', (event) => location.assign(pageFor(event.target.value)));
  $('stop').addEventListener('click', () => send({ command: 'stop' }));
  $('reload').addEventListener('click', () => send({ command: 'reload' }));
  $('run-selected').addEventListener('click', () => {
    if (!state.selected) return;
    const raw = $('run-args').value.trim();
    let args = [];
    if (raw) {
      try {
        args = JSON.parse(raw);
      } catch (_) {
        args = null;
      }
      if (!Array.isArray(args)) {
        $('run-args').classList.add('invalid');
        note('error', 'the arguments are not a JSON array: ' + raw);
        return;
      }
    }
    $('run-args').classList.remove('invalid');
    send({ command: 'run', skill: state.selected, args });
  });
  $('run-args').addEventListener('input', () => $('run-args').classList.remove('invalid'));
}
