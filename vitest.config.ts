import { defineConfig } from 'vitest/config';
import { assemblyScript } from './scripts/assemblyscript.ts';

export default defineConfig({
  plugins: [assemblyScript()],
  test: { include: ['tests/unit/**/*.test.ts'], environment: 'node' },
});
