// mineflayer-pathfinder's surface: goals are plain descriptions that Rust turns into
// azalea pathfinder goals; `goto` resolves when the bot arrives and rejects when no path
// is found or the move times out.

/**
 * mineflayer-pathfinder's base class. Goals here are descriptions Rust walks to, so a goal
 * of a skill's own (a subclass with its own `isEnd`) cannot be followed and is refused.
 */
export class Goal {}

/** A goal about one block: `kind` tells Rust which. */
class BlockGoal extends Goal {
  constructor(kind, x, y, z) {
    super();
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

/** Within reach of the block at `pos` (a Vec3), to look at and use it. */
export class GoalLookAtBlock extends BlockGoal {
  constructor(pos, _world, _options = {}) {
    super("lookAtBlock", pos.x, pos.y, pos.z);
  }
}

/** Within reach of the block at (x, y, z), to dig it: mineflayer-pathfinder's GoalBreakBlock. */
export class GoalBreakBlock extends BlockGoal {
  constructor(x, y, z, _bot, _options = {}) {
    super("lookAtBlock", x, y, z);
  }
}

/** Within reach of the cell at `pos`, standing outside it, to place a block there. */
export class GoalPlaceBlock extends BlockGoal {
  constructor(pos, _world, _options = {}) {
    super("placeBlock", pos.x, pos.y, pos.z);
  }
}

/** In this column, at any height. */
export class GoalXZ extends Goal {
  constructor(x, z) {
    super();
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
export class GoalY extends Goal {
  constructor(y) {
    super();
    this.kind = "y";
    this.y = Math.floor(y);
  }
}

/** Anywhere the goal is not met. */
export class GoalInvert extends Goal {
  constructor(goal) {
    super();
    this.kind = "invert";
    this.goal = goal;
  }
}

/** Any one of the goals. */
export class GoalCompositeAny extends Goal {
  constructor(goals = []) {
    super();
    this.kind = "compositeAny";
    this.goals = goals;
  }
}

/** All the goals at once. */
export class GoalCompositeAll extends Goal {
  constructor(goals = []) {
    super();
    this.kind = "compositeAll";
    this.goals = goals;
  }
}

/** Within `range` of an entity; it moves, so the goal is taken afresh at each step. */
export class GoalFollow extends Goal {
  constructor(entity, range = 1) {
    super();
    this.kind = "follow";
    this.entity = entity;
    this.range = range;
  }
}

/** How the pathfinder may move (mineflayer-pathfinder's Movements); `canDig` is honoured. */
export class Movements {
  constructor(_bot, _mcData) {
    this.canDig = true;
    this.allowParkour = true;
    this.allowSprinting = true;
    this.allow1by1towers = true;
    this.blocksCantBreak = new Set();
    this.scafoldingBlocks = [];
  }
}

export const goals = {
  Goal, GoalBlock, GoalNear, GoalXZ, GoalNearXZ, GoalY, GoalGetToBlock, GoalLookAtBlock, GoalBreakBlock, GoalPlaceBlock,
  GoalInvert, GoalCompositeAny, GoalCompositeAll, GoalFollow,
};

/** The goal as Rust takes it: a follow goal becomes "near where the entity is now". */
function resolve(goal, bot) {
  if (goal instanceof Goal && typeof goal.kind !== "string") {
    throw new TypeError(`pathfinder cannot follow ${goal.constructor.name}: only mineflayer-pathfinder's own goals are supported`);
  }
  if (!goal || typeof goal.kind !== "string") {
    throw new TypeError("pathfinder expects a goal, e.g. new GoalBlock(x, y, z)");
  }
  switch (goal.kind) {
    case "follow": {
      const entity = bot.entities[goal.entity?.id] ?? goal.entity;
      const { x, y, z } = entity.position;
      return { kind: "near", x: Math.floor(x), y: Math.floor(y), z: Math.floor(z), range: goal.range };
    }
    case "invert":
      return { kind: "invert", goal: resolve(goal.goal, bot) };
    case "compositeAny":
    case "compositeAll":
      return { kind: goal.kind, goals: goal.goals.map((inner) => resolve(inner, bot)) };
    default:
      return { ...goal };
  }
}

// What setGoal is pursuing, and which skill run set it: a run's background pursuit ends
// when the next run begins.
let current = null;
let run = 0;

/** Called as each skill run starts. */
export function beginRun() {
  current = null;
  run += 1;
}

export function inject(bot, ops) {
  let movements = new Movements(bot);
  const goto = (goal) => ops.op_odyssey_goto(resolve(goal, bot), { canDig: Boolean(movements.canDig) });
  bot.pathfinder = {
    get movements() {
      return movements;
    },
    setMovements(newMovements) {
      movements = newMovements;
    },
    get goal() {
      return current;
    },
    async goto(goal) {
      await goto(goal);
    },
    /**
     * Walks toward `goal` without waiting; with `dynamic`, keeps re-aiming (for goals that
     * move, like GoalFollow) until another goal is set. `null` stops.
     */
    setGoal(goal, dynamic = false) {
      current = goal;
      if (goal === null) {
        ops.op_odyssey_stop_moving();
        return;
      }
      const mine = run;
      const active = () => current === goal && run === mine;
      const pursue = async () => {
        do {
          await goto(goal).catch(() => {});
          if (dynamic && active()) await bot.waitForTicks(10);
        } while (dynamic && active());
        if (active()) current = null;
      };
      pursue();
    },
    isMoving() {
      return ops.op_odyssey_is_moving();
    },
    stop() {
      current = null;
      ops.op_odyssey_stop_moving();
    },
  };
}
