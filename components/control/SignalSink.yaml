schema_version: 1
component: SignalSink
doc: >
  Ends a signal that no other block reads. hydronet requires every port to be
  connected, and a signal node needs at least one input beside its output;
  connect an output you only want to record to a SignalSink. It adds no
  equation: the value stays available in the result under the name of the
  output (and of sink.input).
ports:
  input: {domain: input, doc: the signal that ends here}
