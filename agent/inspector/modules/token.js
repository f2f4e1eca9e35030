// What the page was opened with: the token (?token=T, with --inspect-token), which the
// inspector wants on every request, and the bot it follows (?bot=NAME, when one process serves
// several: `serve --bots N`; the first bot when none is named). The page's own requests carry
// both on.

const PARAMS = new URLSearchParams(location.search);
const TOKEN = PARAMS.get('token');
export const TOKEN_QUERY = TOKEN ? '?token=' + encodeURIComponent(TOKEN) : '';
export const BOT = PARAMS.get('bot');
/** The query of the page's requests to the inspector (/events, /graph.json). */
export const REQUEST_QUERY = TOKEN_QUERY + (BOT ? (TOKEN_QUERY ? '&' : '?') + 'bot=' + encodeURIComponent(BOT) : '');

/** The page's address following `bot` instead, the token kept. */
export function pageFor(bot) {
  const params = new URLSearchParams(location.search);
  params.set('bot', bot);
  return location.pathname + '?' + params.toString();
}
