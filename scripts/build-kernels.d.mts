export function kernelSources(): string[];
export function kernelModuleText(source: string): Promise<string>;
export function builtPath(source: string): string;
