/**
 * C# on the page, as a language of the student-code seam (src/student/language.ts): the Unity
 * script is compiled in the C# compile worker (csharpCompiler.ts, started on the first C#
 * compile, so a page where nobody writes C# fetches none of it) and its result made the program
 * the sealed sandbox runs (src/student/csharp/program.ts). Imported for its effect by
 * checkTab.ts, so every page that checks or measures student code can read C#.
 */
import { registerLanguage } from '../../student/language';
import { csharpProgram } from '../../student/csharp/program';

registerLanguage('csharp', async () => {
  const { compileCSharpInWorker } = await import('./csharpCompiler');
  return async (exercise, source) =>
    csharpProgram(exercise, source, await compileCSharpInWorker(exercise, source));
});
