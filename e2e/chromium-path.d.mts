export declare const SYSTEM_CHROMIUM: string;
export declare const CHROMIUM_ARGS: readonly string[];
export declare const INSTALL_HELP: string;
export declare function findChromium(): {
  path: string | null;
  source: 'CHROMIUM_PATH' | 'system' | 'playwright' | null;
  problem: string | null;
};
export declare function playwrightChromium(): string | null;
