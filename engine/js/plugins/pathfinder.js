// mineflayer-pathfinder's surface: goals are plain descriptions that Rust turns into
// azalea pathfinder goals; `goto` resolves when the bot arrives and rejects when no path
// is found or the move times out.
/** A goal about one block: `kind` tells Rust which. */
class BlockGoal {
  constructor(kind, x, y, z) {
    this.kind = kind;
    this.x = Math.floor(x);
    this.y = Math.floor(y);
    this.z = Math.floor(z);
  }
}

/** Feet in this block. */
export class GoalBlock extends BlockGoal {
  constructor(x, y, z) {
    super("block", x, y, z);
  }
}

/** Within `range` blocks of this block. */
export class GoalNear extends BlockGoal {
  constructor(x, y, z, range = 1) {
    super("near", x, y, z);
    this.range = range;
  }
}

/** Right next to the block, close enough to dig or use it. */
export class GoalGetToBlock extends BlockGoal {
  constructor(x, y, z) {
    super("getToBlock", x, y, z);
  }
}

/** In this column, at any height. */
export class GoalXZ {
  constructor(x, z) {
    this.kind = "xz";
    this.x = Math.floor(x);
    this.z = Math.floor(z);
  }
}

/** Within `range` blocks of this column. */
export class GoalNearXZ extends GoalXZ {
  constructor(x, z, range = 1) {
    super(x, z);
    this.kind = "nearXZ";
    this.range = range;
  }
}

/** At this height. */
export class GoalY {
  constructor(y) {
    this.kind = "y";
    this.y = Math.floor(y);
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
