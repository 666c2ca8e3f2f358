// Command-line options of `npm run report` (scripts/report.mjs). Pure.
import type { ReportOptions } from './types';

export interface CliOptions extends ReportOptions {
  /** Output folder: report.md and report/*.png are written there. */
  out: string;
}

export const DEFAULTS: CliOptions = { width: 480, height: 270, n: 8, draws: 21, out: 'docs' };
/** The small version CI runs (e2e/report.spec.ts): seconds instead of minutes. */
export const QUICK: ReportOptions = { width: 160, height: 90, n: 2, draws: 5 };

export const USAGE = 'usage: node scripts/report.mjs [--size WxH] [--n N] [--draws D] [--out DIR] [--quick]';

/** `--size WxH --n N --draws D --out DIR --quick` to options (explicit ones win over --quick); throws on bad input. */
export function parseArgs(argv: readonly string[]): CliOptions {
  const given: Partial<CliOptions> = {};
  let quick = false;
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i] ?? '';
    const value = (): string => {
      const v = argv[++i];
      if (v === undefined) throw new Error(`${a} needs a value; ${USAGE}`);
      return v;
    };
    if (a === '--quick') quick = true;
    else if (a === '--size') {
      const m = /^(\d+)x(\d+)$/.exec(value());
      if (!m) throw new Error(`--size must be WxH, e.g. 480x270; ${USAGE}`);
      given.width = Number(m[1]);
      given.height = Number(m[2]);
    } else if (a === '--n' || a === '--draws') {
      const v = Number(value());
      const max = a === '--n' ? 16 : 1000;
      if (!Number.isInteger(v) || v < 1 || v > max) throw new Error(`${a} must be an integer in 1..${max}; ${USAGE}`);
      if (a === '--n') given.n = v;
      else given.draws = v;
    } else if (a === '--out') given.out = value();
    else throw new Error(`unknown option "${a}"; ${USAGE}`);
  }
  const o: CliOptions = { ...DEFAULTS, ...(quick ? QUICK : {}), ...given };
  if (o.width < 64 || o.height < 36 || o.width > 1920 || o.height > 1080) throw new Error(`--size must be within 64x36..1920x1080; ${USAGE}`);
  return o;
}
