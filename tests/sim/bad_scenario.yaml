# A scenario with a misspelt key: tandem-sim must name the file, the line and the key.
name: bad
task: ../../model/tasks/button_press/task.yaml
duration: 1
plant:
  armature: 0.1
  fricton: true
