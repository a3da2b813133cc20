"""Model, State, elastic terms, contacts, stability estimates and the simulate() frame loop."""
