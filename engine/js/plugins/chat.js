// `bot.chat`: a message to the server; one that starts with "/" is sent as a command.
export function inject(bot, ops) {
  bot.chat = (message) => {
    ops.op_odyssey_chat(String(message));
  };
}
