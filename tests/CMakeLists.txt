# ctest labels: `fast` for every test that took 2 s or less on a 2-core machine (526 tests, 41 s in all
# with -j 2), `slow` for those below (43 tests, 412 s of test time: whole scenes through the executable, calibration chains,
# the discrepancy loop). `ctest --test-dir build -L fast` is the quick check while coding. A new test is fast
# unless it is named here; measured with the suite's own timings (ctest's "Passed ... sec").
set(ROLLSIM_SLOW_TESTS
  CheckCommand.PlannedKeysAreTheNumbersAMachinesPassAndItsPenetrometerWrite
  WallOutput.TheMachinesRollersAreInThePassSnapshotsAndParaViewReadsThem
  BlowUpRun.TheMachinesPassIsWatchedToo
  CheckpointResume.KilledWithSigkillAfterACheckpointResumesToTheSameRun
  CheckpointResume.StoppedWithSigtermWritesACheckpointAndResumesToTheSameRun
  ClodBreakage.NinetyMillimetreClodStaysWholeBelowAThresholdHeightAndBreaksAbove
  ClodBreakage.WithThePapersBondValuesAClodSurvivesATwoMetreDrop
  DesignStudy.RadiusByBallastGridGivesOneTableAndResponseSurfaces
  DrivenRoller.MeanMotorPowerEqualsTheMeanRateOfWorkOnTheSoil
  MachinePass.LoweredOntoTheSoilItIsLetGoOnceTheSoilCarriesItAndThenFloats
  MachinePass.ReducedSeedbedFinishingPassWritesEverySeries
  MachineScene.ReducedSeedbedFinishingRunsFromTheCommandLineAndWritesEveryOutput
  FieldRunScene.AReducedBedPassedAndReadAtTwoPointsKeepsWhatThePassBroke
  PaperBedScene.ReducedBedHoldsTable1sClodsAndFinesAndSettlesToItsDepth
  PassCheckpoint.CheckpointsDoNotChangeThePass
  PassCheckpoint.KilledWithSigkillInThePassResumesToTheSameRun
  PassCheckpoint.StoppedWithSigtermInThePassWritesACheckpointAndResumesToTheSameRun
  PenetrationScene.FirmnessGrowsWithDepthAndWithBondStiffness
  PenetrationScene.TheNeedleBreaksBondsThatCanBreakAlongItsPath
  Penetrometer.AFrozenShellHoldsTheColumnWhereTheBedHadIt
  Penetrometer.AStifferSoilIsFirmer
  Penetrometer.FirmnessGrowsWithDepthInASettledBed
  Penetrometer.TheColumnKeepsTheSpheresAroundTheProbe
  RigidClod.DroppedFlatOnSteelReboundsWithThePairsRestitution
  RigidClod.RoundClodOnATiltedPlateStaysBelowTheRollingFrictionAndRollsAbove
  RollerOnBed.HeavierRollersSinkDeeperAndWiderRollersLess
  RollerOnBed.SinkageConvergesWithTheCouplingInterval
  ShippedCalFiles.TheFirmnessCalibrationRunsEndToEnd
  ShippedCalFiles.TheDuctileFirmnessCalibrationRunsEndToEnd
  ShippedCalFiles.TheFineFirmnessCalibrationRunsEndToEnd
  ShippedCalFiles.TheStackingCalibrationRunsEndToEnd
  SlurmSweep.SubmitsTheUnfinishedRowsAsAJobArrayAndGathersThemThroughTheResumeLogic
  SoilBed.OneClodIsOneClodSetDownOnTheFloor
  SoilBed.SmallBedSettlesWithARoughTopIsSavedAndGoesOnAtRestWhenReadBack
  SoilBed.VolumeFractionsFollowTable1
  StackingScene.PileAngleRisesWithSlidingAndRollingFriction
  StackingScene.TheStopWaitsUntilTheBaffleHasReleasedTheSoil
  TemplateCacheScene.AFileThatDoesNotReadIsPackedAgain
  UndeclaredEffect.ConfinementIsNamedAndHalvesTheHeldOutError
  UndeclaredEffect.DataFromTheBaselineItselfHaveNoMissingEffect
  UndeclaredEffect.LoadingRateIsNamedAndHalvesTheHeldOutError
  UndeclaredEffect.MoistureIsNamedAndHalvesTheHeldOutError
  UndeclaredEffect.PlasticCompactionIsNamedAndHalvesTheHeldOutError
)

# Tests mirror the source tree: tests/<folder>/ tests <folder>/.
add_subdirectory(support)
add_subdirectory(dem)
add_subdirectory(mbd)
add_subdirectory(coupling)
add_subdirectory(calibration)
add_subdirectory(lab)
add_subdirectory(discrepancy)
add_subdirectory(app)
# the fuzz targets replayed on their corpora (a libFuzzer build, ROLLSIM_FUZZ=ON, adds the folder itself)
if(NOT ROLLSIM_FUZZ)
  add_subdirectory(fuzz)
endif()
