// The suite on Firefox ESR (through geckodriver, on the X display: not -headless).
import { firefox } from './harness.js';
import { engineSuite } from './suite.js';

engineSuite(firefox());
