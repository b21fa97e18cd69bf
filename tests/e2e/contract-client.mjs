// A client of the contract: calls every operation of api/openapi.yaml once through web/js/api.js,
// whose types come from the generated web/js/api-types.d.ts. tsc checks this file (tsconfig.json),
// so a route, request field or response field renamed in the contract fails the type check;
// contract-routes.test.mjs runs it against a real server and validates every answer.
import { apiDelete, apiGet, apiPost, ProblemError } from '../../web/js/api.js';

/** @typedef {import('../../web/js/api.js').PathOf<'get'>} GetPath */
/**
 * @template {string} T
 * @typedef {import('../../web/js/api.js').Concrete<T>} Concrete
 */
/**
 * @template {string} S
 * @template {import('../../web/js/api.js').Method} M
 * @typedef {import('../../web/js/api.js').OperationOf<S, M>} OperationOf
 */
/**
 * @template O
 * @typedef {import('../../web/js/api.js').SuccessBody<O>} SuccessBody
 */

/** @param {boolean} ok @param {string} what */
function expect(ok, what) {
  if (!ok) throw new Error(`contract client: ${what}`);
}

/**
 * The Location of an accepted job (the header, which the body repeats), or a failure.
 * @template L
 * @param {{ status: number, location: L | null, body: { location: string } }} answer
 * @returns {L}
 */
function locationOf(answer) {
  expect(answer.status === 202 && answer.location !== null, `a job POST answers 202 with a Location (got ${answer.status})`);
  expect(answer.body.location === answer.location, `the Location header ${answer.location} is the body's ${answer.body.location}`);
  return /** @type {L} */ (answer.location);
}

/**
 * Polls a job until it has ended; resolves with its final status (typed from the contract).
 * @template {string} S
 * @param {S & Concrete<GetPath>} location
 * @returns {Promise<SuccessBody<OperationOf<S, 'get'>>>}
 */
async function finished(location) {
  for (let i = 0; i < 1200; ++i) {
    const { body } = await apiGet(location);
    const state = /** @type {{ state: string }} */ (/** @type {unknown} */ (body)).state;
    if (state !== 'queued' && state !== 'running') return body;
    await new Promise((ok) => setTimeout(ok, 100));
  }
  throw new Error(`contract client: ${location} did not end within 120 s`);
}

/**
 * DELETE of a job that has ended: 409 (a ProblemError), the job already finished. The job runner
 * stores a job's end and forgets it as running under one lock (src/service/job_runner.cpp, `run`),
 * so a job whose status says it ended is never answered 202 "cancelling".
 * @param {() => Promise<{ body: { state: string } }>} cancel
 */
async function expectAlreadyFinished(cancel) {
  try {
    const answer = await cancel();
    throw new Error(`cancelling an ended job answered ${answer.body.state}, not 409`);
  } catch (e) {
    expect(e instanceof ProblemError && e.status === 409, `cancelling an ended job is 409 (got ${e})`);
  }
}

/**
 * The scenario. `inputs` are texts the test makes: a recording (diagnosis), a tracker recording
 * (registration) and the two raw traces of recording assembly.
 * @param {{ recordingCsv: string, trackerCsv: string, jointsHal: string, measurementsCsv: string,
 *           jointPeriodS: number }} inputs
 */
export async function callEveryRoute(inputs) {
  const preset = 'paper-prototype';

  // ---- service ----
  const health = await apiGet('/api/v1/health');
  expect(health.body.status === 'ok', 'health is ok');
  const version = await apiGet('/api/v1/version');
  expect(version.body.api_version === 'v1', 'api version v1');
  const tables = await apiGet('/api/v1/reference/paper-tables');
  expect(tables.body.tables.combined.dx_mm.max > 0, 'the combined table');
  await apiGet('/api/v1/openapi.yaml');

  // ---- geometry ----
  const presets = await apiGet('/api/v1/presets');
  expect(presets.body.presets.some((p) => p.name === preset), 'the prototype preset is listed');
  const { body: geometry } = await apiGet(`/api/v1/presets/${preset}`);
  const validated = await apiPost('/api/v1/geometries/validate', geometry);
  expect(validated.body.home_q_mm.length === 6, 'home joints of the validated geometry');

  // ---- kinematics ----
  const ik = await apiPost('/api/v1/ik', {
    preset, include_conditioning: true,
    poses: [{ position_mm: [0, 0, 278.256] }, { position_mm: [10, -5, 275], rotation_deg: [1, -0.5, 2] },
      { position_mm: [500, 0, 278.256] }],
  });
  const [home, , far] = ik.body.results;
  expect(home.reachable && home.q_mm.length === 6, 'home is reachable');
  expect(!far.reachable && far.failure.leg >= 0, 'a far pose is not, with the failing leg');
  const fk = await apiPost('/api/v1/fk', { preset, joints_mm: [[0, 0, 0, 0, 0, 0], [1, 2, 3, 4, 5, 6]], include_conditioning: true });
  const [atHome] = fk.body.results;
  expect(atHome.status === 'converged' && atHome.pose.position_mm.length === 3, 'FK of home converges');

  // ---- motions (answered at once) ----
  const motion = await apiPost('/api/v1/motions', {
    preset, start: { position_mm: [0, 0, 278.256] }, goal: { position_mm: [10, -5, 275], rotation_deg: [1, -0.5, 2] },
    space: 'task', blend: 'smoothstep', steps: 10,
  });
  expect(motion.body.status === 'ok', `a task-space line (${motion.body.status})`);
  const spiral = await apiPost('/api/v1/motions/spirals', { preset, step_mm: 1, max_radius_mm: 2, steps_per_leg: 5 });
  expect(spiral.body.legs.length > 0, 'a spiral has legs');

  // ---- jobs: studies (one cancelled), evaluations, maps, optimizations, diagnoses, checks ----
  const smallGrid = { grid: { x_mm: { min: -10, max: 10, step: 10 }, y_mm: { min: -10, max: 10, step: 10 }, z_mm: { min: 278.256, max: 278.256 } } };
  const study = await apiPost('/api/v1/studies', {
    preset, tolerances: { bar_length_mm: 0.2, axis_orientation_arcmin: 20 }, workspace: smallGrid, samples_per_pose: 50, seed: 3,
  });
  const studyLocation = locationOf(study);
  const big = await apiPost('/api/v1/studies', {
    preset, tolerances: { bar_length_mm: 0.2 },
    workspace: { grid: { x_mm: { min: -30, max: 30, step: 1 }, y_mm: { min: -30, max: 30, step: 1 }, z_mm: { min: 278.256, max: 278.256 } } },
    samples_per_pose: 2000, seed: 4,
  });
  const cancelled = await apiDelete(locationOf(big));
  expect(['cancelled', 'cancelling'].includes(cancelled.body.state), `a fresh study is cancelled (${cancelled.body.state})`);
  const studied = await finished(studyLocation);
  expect(studied.state === 'succeeded' && studied.result !== undefined && studied.result.poses.length === 9,
    `the study succeeded over 9 poses (${studied.state})`);
  await expectAlreadyFinished(() => apiDelete(studyLocation));
  expect((await apiGet('/api/v1/studies')).body.jobs.length >= 2, 'the study list has both studies');

  const evaluation = locationOf(await apiPost('/api/v1/evaluations', {
    candidates: [{ preset }, { name: 'prototype again', preset }],
    tolerances: { bar_length_mm: 0.1, axis_orientation_arcmin: 10 }, workspace: smallGrid, samples_per_pose: 20, seed: 1,
  }));
  const evaluated = await finished(evaluation);
  expect(evaluated.state === 'succeeded' && evaluated.result?.candidates.length === 2, 'two candidates evaluated');
  await expectAlreadyFinished(() => apiDelete(evaluation));
  await apiGet('/api/v1/evaluations');

  const map = locationOf(await apiPost('/api/v1/maps', { preset, kind: 'conditioning', workspace: smallGrid }));
  const mapped = await finished(map);
  expect(mapped.state === 'succeeded', `the conditioning map succeeded (${mapped.state})`);
  await expectAlreadyFinished(() => apiDelete(map));
  await apiGet('/api/v1/maps');

  const optimization = locationOf(await apiPost('/api/v1/optimizations', {
    preset,
    design_space: { parameterization: 'symmetric', variables: { bar_length_mm: { max_change: 60 }, platform_half_angle_deg: { min: -30, max: 30 } } },
    tolerances: { bar_length_mm: 0.2, axis_position_mm: 0.1, axis_orientation_arcmin: 20 },
    workspace: { grid: { x_mm: { min: -10, max: 10, step: 10 }, y_mm: { min: -10, max: 10, step: 10 }, z_mm: { min: 0, max: 0 } } },
    objective: { kind: 'first_order', horizontal_weight: 1 },
    search: { method: 'slsqp', starts: 1, max_evaluations: 100, seed: 1 },
    study: { samples_per_pose: 20, seed: 1 },
  }));
  const optimized = await finished(optimization);
  expect(optimized.state === 'succeeded', `the optimization succeeded (${optimized.state})`);
  await expectAlreadyFinished(() => apiDelete(optimization));
  await apiGet('/api/v1/optimizations');

  const diagnosis = locationOf(await apiPost('/api/v1/diagnoses', { preset, recording_csv: inputs.recordingCsv, screw_lead_mm: 10 }));
  const diagnosed = await finished(diagnosis);
  expect(diagnosed.state === 'succeeded' && diagnosed.result !== undefined, `the diagnosis succeeded (${diagnosed.state})`);
  await expectAlreadyFinished(() => apiDelete(diagnosis));
  await apiGet('/api/v1/diagnoses');

  const check = locationOf(await apiPost('/api/v1/checks', {
    budget: {
      name: '0.1 mm placement', tolerances: { bar_length_mm: 0.2, axis_position_mm: 0.1, axis_orientation_arcmin: 20 },
      workspace: { grid: { x_mm: { min: -10, max: 10, step: 10 }, y_mm: { min: -10, max: 10, step: 10 }, z_mm: { min: 0, max: 0 } } },
      workspace_origin: 'home', monte_carlo: { samples_per_pose: 300, seed: 1, confidence: 0.95 },
      limits: [
        { name: 'horizontal deviation', quantity: 'monte_carlo_horizontal_max', max_mm: 0.1 },
        { name: 'horizontal deviation p99', quantity: 'monte_carlo_horizontal_quantile', quantile: 0.99, max_mm: 0.1 },
        { name: 'bars apart', quantity: 'bar_clearance', min_mm: 10 },
      ],
    },
    candidates: [{ preset }],
  }));
  const checked = await finished(check);
  expect(checked.state === 'succeeded' && checked.result?.candidates[0].limits.length === 3, `the check succeeded (${checked.state})`);
  await expectAlreadyFinished(() => apiDelete(check));
  await apiGet('/api/v1/checks');

  // ---- commissioning (answered at once), fed by the diagnosis ----
  const plan = await apiPost('/api/v1/plans', { preset, instrument: { kind: 'position', position_noise_mm: 0.005 }, effects: ['backlash'], stops: 40, candidates: 300 });
  expect(plan.body.measured_stops === 40, 'a plan of 40 measured stops');
  const registration = await apiPost('/api/v1/registrations', { preset, tracker_csv: inputs.trackerCsv });
  expect(registration.body.recording_csv.length > 0, 'a registration gives a base-frame recording');
  const model = diagnosed.result?.calibrated_model;
  if (!model) throw new Error('contract client: the diagnosis has no calibrated model');
  const compensation = await apiPost('/api/v1/compensations', {
    preset, calibrated_model: model,
    poses: [{ position_mm: [1, 2, 280] }], rows: 21, formats: ['linuxcnc_type0', 'csv'],
  });
  expect(compensation.body.export.tables.length === 6, 'one compensation table per joint');

  // ---- recording assembly ----
  const assembled = await apiPost('/api/v1/recordings/assemble', {
    joints: { text: inputs.jointsHal, name: 'joints.hal', period_s: inputs.jointPeriodS,
      columns: ['q1_mm', 'q2_mm', 'q3_mm', 'q4_mm', 'q5_mm', 'q6_mm', 'load_N'] },
    measurements: { text: inputs.measurementsCsv, name: 'measurements.csv' },
  });
  expect(assembled.body.report.stops_accepted > 0, 'assembly accepted stops');
}
