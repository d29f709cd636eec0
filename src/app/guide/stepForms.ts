/**
 * The guide steps that are a form rather than a scene: Question 1's practice quiz (`q1`, on
 * Pong) and the reflection (`reflection`, on Pool). The panel mounts a step's form under its
 * to-do list; "Show me" in the quiz sets Pong up through the page's guide host.
 */
import { pageStorage } from '../storage';
import type { GuideHost } from './host';
import { mountQuiz } from './quizForm';
import { mountReflection } from './reflectionForm';
import type { GuideStep } from './steps';

export function mountStepForm(step: GuideStep, into: HTMLElement, host: GuideHost): void {
  if (step.id === 'q1') {
    const here = host.page === step.setup.page;
    mountQuiz(
      into,
      here
        ? (s) =>
            host.apply({
              ...step,
              setup: { page: 'pong', physics: s.physics, debug: s.debug, demo: s.demo },
            })
        : null,
    );
  } else if (step.id === 'reflection') mountReflection(into, pageStorage());
}
