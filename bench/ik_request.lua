-- wrk script: one single-pose IK request per call (POST /api/v1/ik).
wrk.method = "POST"
wrk.headers["Content-Type"] = "application/json"
wrk.body = '{"preset":"paper-prototype","poses":[{"position_mm":[10.0,-5.0,275.0],"rotation_deg":[0.5,-0.2,1.0]}]}'

done = function(summary, latency, requests)
  io.write(string.format("summary: requests=%d duration_s=%.2f rps=%.0f p50_ms=%.3f p99_ms=%.3f max_ms=%.3f errors=%d non2xx=%d\n",
    summary.requests, summary.duration / 1e6, summary.requests / (summary.duration / 1e6),
    latency:percentile(50) / 1000, latency:percentile(99) / 1000, latency.max / 1000,
    summary.errors.connect + summary.errors.read + summary.errors.write + summary.errors.timeout,
    summary.errors.status))
end
