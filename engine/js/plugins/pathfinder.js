// mineflayer-pathfinder's surface: goals are plain descriptions that Rust turns into
// azalea pathfinder goals; `goto` resolves when the bot arrives and rejects when no path
// is found or the move times out.
export class GoalBlock {
  constructor(x, y, z) {
    this.kind = "block";
    this.x = Math.floor(x);
    this.y = Math.floor(y);
    this.z = Math.floor(z);
  }
}

export class GoalNear {
  constructor(x, y, z, range = 1) {
    this.kind = "near";
    this.x = Math.floor(x);
    this.y = Math.floor(y);
    this.z = Math.floor(z);
    this.range = range;
  }
}

export class GoalXZ {
  constructor(x, z) {
    this.kind = "xz";
    this.x = Math.floor(x);
    this.z = Math.floor(z);
  }
}

export class GoalNearXZ {
  constructor(x, z, range = 1) {
    this.kind = "nearXZ";
    this.x = Math.floor(x);
    this.z = Math.floor(z);
    this.range = range;
  }
}

export class GoalY {
  constructor(y) {
    this.kind = "y";
    this.y = Math.floor(y);
  }
}

/** Stand next to the block, close enough to dig or use it. */
export class GoalGetToBlock {
  constructor(x, y, z) {
    this.kind = "getToBlock";
    this.x = Math.floor(x);
    this.y = Math.floor(y);
    this.z = Math.floor(z);
  }
}

export const goals = { GoalBlock, GoalNear, GoalXZ, GoalNearXZ, GoalY, GoalGetToBlock };

export function inject(bot, ops) {
  bot.pathfinder = {
    async goto(goal) {
      if (!goal || typeof goal.kind !== "string") {
        throw new TypeError("pathfinder.goto expects a goal, e.g. new GoalBlock(x, y, z)");
      }
      await ops.op_odyssey_goto({ ...goal });
    },
    stop() {
      ops.op_odyssey_stop_moving();
    },
  };
}
