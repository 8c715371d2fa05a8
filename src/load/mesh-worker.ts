/// <reference lib="webworker" />
// The app's mesh worker (started by start-worker.ts): see mesh-service.ts.
import { serveMeshRequests } from './mesh-service';

serveMeshRequests();
