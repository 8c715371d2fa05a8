/** `import bytes from './x.as.ts?wasm'`: the AssemblyScript file compiled to WebAssembly, base64 (scripts/assemblyscript.ts). */
declare module '*.as.ts?wasm' {
  const base64: string;
  export default base64;
}
