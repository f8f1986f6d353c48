"""The executor of section 4.3.2: pipeline stages on a backend, grasp controller in the loop, reports."""
