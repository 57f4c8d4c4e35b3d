/** Drag-and-drop of a structure file anywhere on the page. */
import { byId } from './dom.ts';

export function installDropTarget(onFile: (file: File) => void, onInvalid: (msg: string) => void): void {
  const hint = byId('drop-hint');
  let depth = 0;
  const hasFiles = (e: DragEvent) => !!e.dataTransfer && [...e.dataTransfer.types].includes('Files');
  window.addEventListener('dragenter', (e) => {
    if (!hasFiles(e)) return;
    e.preventDefault();
    depth++;
    hint.hidden = false;
  });
  window.addEventListener('dragover', (e) => {
    if (!hasFiles(e)) return;
    e.preventDefault();
    e.dataTransfer!.dropEffect = 'copy';
  });
  window.addEventListener('dragleave', (e) => {
    if (!hasFiles(e)) return;
    depth = Math.max(0, depth - 1);
    if (depth === 0) hint.hidden = true;
  });
  window.addEventListener('drop', (e) => {
    if (!hasFiles(e)) return;
    e.preventDefault();
    depth = 0;
    hint.hidden = true;
    const files = e.dataTransfer!.files;
    if (files.length === 0) return;
    if (files.length > 1) onInvalid(`Dropped ${files.length} files; opening only ${files[0]!.name}`);
    onFile(files[0]!);
  });
}
