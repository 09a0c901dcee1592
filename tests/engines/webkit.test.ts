// The suite on WebKitGTK (MiniBrowser through WebKitWebDriver, started with LANG=en_US.UTF-8).
import { webkit } from './harness.js';
import { engineSuite } from './suite.js';

engineSuite(webkit());
