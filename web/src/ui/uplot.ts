// uPlot, imported with a valid locale in place (./uplot-language.ts). Import uPlot from here.
import { restoreLanguage } from './uplot-language';
import uPlot from 'uplot';

restoreLanguage();

export default uPlot;
